# What a robot perceives at `stamp`, as its perception publishes it for the ROS robot backend:
# the observations that changed since its last message (every observation in the first message
# a new subscriber gets), and how many fault reports its fault detection has published on the
# fault topic so far (and how many repair or recovery reports on the repair topic). A message with no observations says "nothing changed up to `stamp`".
# The backend reports a skill as ended only once perception has caught up with the skill's end
# (a message stamped at or after it, and every fault and repair report counted there received), so the
# agent never decides on perception older than the outcome it reacts to (docs/ros.md).
time stamp
airet_msgs/Observation[] observations
uint32 faults_published
uint32 repairs_published
