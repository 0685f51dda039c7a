# Case study 4, scenario 4-A (thesis §5-2-4): Tiago1's left servomotor has failed. The tree picks
# with the left arm first and falls back to the right one only if that desire fails; the baseline
# does not reason on the fault report, so it keeps retrying the broken left arm until time is up.
id: 4-A
title: Component failure (baseline)
framework: baseline
robot: Tiago1
task: pick TomatoBox1
tree: ../trees/pick-left-then-right.xml
world: ../worlds/airlab/world-left-servomotor-fault.yaml
seed: 1
time_budget: 90
expect:
  result: fail
  irrecoverable: false
  first_action: {task: pick, side: left, gripper_type: ServoElectricGripper, outcome: fail}
  last_action: {task: pick, side: left, outcome: fail}
