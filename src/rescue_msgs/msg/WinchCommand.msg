# A command to the davit winch and release hook.
std_msgs/Header header
uint8 HOLD=0
uint8 LOWER=1
uint8 HOIST=2
uint8 RELEASE=3
uint8 ARM_ON_LOAD=4                # arm the on-load override (refused unless winch.on_load_release)
uint8 RECOVER=5                    # start the recovery sequence (speed = hoist speed, 0 = default)
uint8 mode
float64 speed                    # [m/s] wire speed magnitude (>= 0); ignored for HOLD and RELEASE
bool lift_on_crest               # RECOVER: lift off only while the boat heaves upward
