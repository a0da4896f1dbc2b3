# State of the wire sling from the boom tip to the boat's hook. Frame of header: "world".
std_msgs/Header header
float64 unstretched_length       # [m] wire paid out by the winch (unstretched)
float64 length                   # [m] current tip-to-hook distance
float64 tension                  # [N] wire tension (0 when slack or released)
float64 payout_speed             # [m/s] winch payout speed, + lowering
bool slack                       # true when length <= unstretched_length
bool hooked                      # false once the hook is released
string hook_state                # "locked", "armed" (interlock reads waterborne), "override" (on-load override armed) or "released"
bool interlock_waterborne        # what the hydrostatic interlock reads (buoyancy fraction >= winch.waterborne_fraction)
bool override_armed              # the on-load override is armed (/winch/arm_on_load)
bool safety_pin                  # the release handle's safety pin is still in
float64 peak_tension             # [N] largest tension while hooked, so far (snatch loads)
float64 peak_over_weight         # [-] peak_tension over the boat's weight
uint32 slack_taut_events         # times the hooked fall went from slack to taut
float64 absorber_stroke          # [m] shock absorber's stroke (winch.shock_absorber; 0 without)
