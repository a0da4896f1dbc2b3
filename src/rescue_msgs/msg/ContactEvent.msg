# One phase change of one boat-ship contact (Hertz compression, permanent-indentation restitution).
# Frame: header.frame_id is "world" (inertial, REP-103: x bow, y port, z up, origin midship on the still waterline).
uint8 COMPRESSION=1
uint8 RESTITUTION=2
uint8 SEPARATED=3

std_msgs/Header header
uint32 contact_id                # one id per contact, from first touch to separation
uint8 phase                      # COMPRESSION (first touch), RESTITUTION (at peak), SEPARATED
float64 normal_force             # [N] contact normal force at this instant (>= 0)
float64 penetration              # [m] indentation depth at this instant (>= 0)
float64 normal_velocity          # [m/s] relative normal velocity, + approaching (outgoing speed is negative at SEPARATED)
float64 impact_velocity          # [m/s] relative normal velocity at first touch, + approaching
float64 peak_force               # [N] largest normal force of this contact so far
float64 max_penetration          # [m] largest indentation of this contact so far
float64 permanent_indentation    # [m] indentation left after unloading, d_p = d_m (1 - e^2) (of the Hertz part, with a fender)
geometry_msgs/Point point        # [m] contact point, world frame
geometry_msgs/Vector3 normal     # unit normal from the ship's side toward the boat, world frame
string boat_point                # name of the boat's contact sphere (e.g. "bow_port")
float64 fender_deflection        # [m] the fender's share of the penetration (boat.fender; 0 without)
