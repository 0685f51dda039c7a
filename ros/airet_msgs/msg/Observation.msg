# A symbolic observation, as a robot's perception publishes it for the ROS robot backend:
# whether a predicate holds (airet::skills::Predicate names: isHolding, isReachable, isAt,
# isSpotEmpty, isPlacedAt, isUpright, isTipped) and how sure the sensor is.
time stamp
string predicate
string subject       # e.g. the object
string argument      # e.g. the arm; empty when the predicate has none
bool value
float64 confidence   # probability that value is the truth
