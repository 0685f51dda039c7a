# A decision: the reasoner's answer to a query (source "reason") or the action the agent chose
# during a mission (source "mission").
time stamp
string source         # reason | mission
string robot
string task           # pick | place | move
string object
string target
string chosen         # the feasible action with the highest prior (reason) or the action the
                      # agent started (mission); empty: none (idle)
float64 chosen_prior
airet_msgs/CandidateAction[] actions
float64 idle_prior
string status         # mission: the selector's status, RUNNING | SUCCESS | FAILURE (a decline:
                      # the robot stays idle); reason: empty
string reason         # mission: why, as the mission's story tells it; reason: empty
