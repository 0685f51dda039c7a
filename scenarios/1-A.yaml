# Case study 1, scenario 1-A (thesis §5-2-1, Table 6-1): an ill-posed task with the baseline.
# CerealBox1 (0.20 m) is wider than the servo-electric grippers open (0.15 m). Without a reasoner
# the baseline picks in its fixed template order (pickRight first, as its 2022 templates list it)
# and the closing gripper tips the box over: irrecoverable.
id: 1-A
title: Ill-posed task (baseline)
framework: baseline
robot: Tiago1
task: pick CerealBox1
tree: ../trees/pick.xml
world: ../worlds/airlab/world.yaml
baseline_order: [right, left]
seed: 1
time_budget: 90
expect:
  result: fail
  irrecoverable: true
  first_action: {task: pick, side: right, gripper_type: ServoElectricGripper, outcome: fail}
