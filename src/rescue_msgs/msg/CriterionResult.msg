# One assessed criterion of a launch (rescue_sim.assessment; README table of criteria).
string name                      # e.g. "lowering_speed", "side_impact_speed"
float64 value                    # in unit (0 when not measured yet: see measured)
bool measured                    # false while the run has not produced the quantity
float64 limit                    # in unit
string unit                      # e.g. "m/s", "m/s^2", "s", "m", "-"
string source                    # where the limit comes from (LSA Code paragraph, scenario key)
float64 weight                   # weight in the 0-100 score
bool required                    # the overall pass needs this criterion
bool passed
string detail                    # human-readable context ("released 0.02 s after waterborne")
