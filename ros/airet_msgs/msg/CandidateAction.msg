# One candidate action of a Reason answer (airet reason --json "actions" entry).
string id             # action individual, e.g. PickVacBoxTiago1Left; empty when no type fits
string action_type    # e.g. PickVacBox
string arm            # empty for a move
string side           # left | right | empty
string gripper
string gripper_type   # the gripper's most specific class
bool feasible         # every constraint decided and satisfied
bool decidable        # false: a constraint lacked a property
float64 prior         # E as the engine receives it (infeasible: the infeasible prior)
float64 reliability   # E from the network alone
airet_msgs/Violation[] violations
airet_msgs/Factor[] factors
