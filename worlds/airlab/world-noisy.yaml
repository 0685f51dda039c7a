# The AIR-lab store with imperfect perception: every symbolic observation is wrong 5 % of the
# time, and isReachable (a motion-planning check in the thesis) 10 % of the time.
airet_world: 1
extends: world.yaml
perception:
  noise: 0.05
  predicates: {isReachable: 0.10}
