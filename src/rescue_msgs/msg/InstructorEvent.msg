# One line of the instructor's log: a fault injected, cleared or ended, or a consequence.
# header.stamp is simulation time; header.frame_id "world".
std_msgs/Header header
string kind                      # "injected", "cleared", "ended", "consequence", "refused" or "action"
string fault                     # the fault type ("" when none)
string detail                    # what happened, e.g. "hook opened on load at 3.02 s, keel 4.1 m above water"
