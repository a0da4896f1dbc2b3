# The coxswain's helm after the release. Frame: the boat's body frame (x forward, y port, z up).
std_msgs/Header header
float64 throttle                 # [-1, 1] fraction of boat.propulsion.max_thrust, + ahead
float64 steering                 # [rad] thrust angle at the propeller, + turns the bow to port
