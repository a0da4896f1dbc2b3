# The painter: a tension-only line from a point on the ship to the boat's bow.
# Frame: header.frame_id "world"; the ends are in /tf's ship and boat frames (scenario painter.*).
std_msgs/Header header
float64 length                   # [m] distance ship point to boat point
float64 unstretched_length       # [m] the line's length L
float64 tension                  # [N] (0 when slack or let go)
bool slack                       # true when the line carries no load
bool attached                    # false once let go (/painter/release) or parted
