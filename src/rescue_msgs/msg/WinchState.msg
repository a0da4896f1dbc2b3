# The davit winch as a machine: drum, brake, governor, hoist motor. Frame: none (scalars
# along the wire); header.stamp is simulation time.
std_msgs/Header header
string mode                      # "hold", "lower", "hoist", "lever" (a trainee on /winch/brake) or "tension" (constant tension)
float64 payout                   # [m] wire paid out (unstretched)
float64 payout_speed             # [m/s] + lowering
float64 drum_speed               # [rad/s] + paying out
float64 brake_lever              # [0, 1] 0 applied, 1 fully lifted
float64 brake_torque             # [N m] brake friction on the drum, + holding the load
float64 governor_torque          # [N m] centrifugal governor's braking torque
float64 motor_torque             # [N m] hoist motor, + hoisting
bool governor_active             # the governor's shoes touch
bool motor_on                    # the hoist motor drives
bool slipping                    # the drum moves against what the brake or the motor asked
string[] active_faults           # the instructor's faults acting now (README table)
float64 tension_setpoint         # [N] the constant-tension setpoint while mode is "tension", else 0
float64 peak_over_weight         # [-] peak wire tension over the boat's weight, so far
