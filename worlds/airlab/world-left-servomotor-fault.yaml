# Case study 4 (Table 6-1, 4-A / 4-B): Tiago1's left servomotor fails before the task starts.
# The left arm then does not move and every pick with it fails; fault detection reports the
# servomotor after 10 s or after 2 failed attempts, whichever comes first. The right arm works.
airet_world: 1
extends: world.yaml
faults:
  - component: ServomotorLeftTiago1
    at_time: 0.0
    detection: {delay: 10.0, failed_attempts: 2, confidence: 0.95}
