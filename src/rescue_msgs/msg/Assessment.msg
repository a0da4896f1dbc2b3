# The running assessment of a trainee's launch. header.stamp is simulation time.
std_msgs/Header header
CriterionResult[] criteria
float64 score                    # [0, 100] the passed criteria's share of the weights
bool passed                      # every required criterion passed
bool final                       # the run's end (scenario duration reached)
