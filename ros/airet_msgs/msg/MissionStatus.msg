# The state of a mission (a behaviour tree run by the agent) after a tick.
time stamp
string tree           # the tree file
string status         # RUNNING | SUCCESS | FAILURE | IDLE
uint32 ticks
float64 elapsed_s     # backend time since the mission started
string last_action    # the skill started last ("pick", "move", ...), with its parameters
