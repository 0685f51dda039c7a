# Case study 4, scenario 4-B: the same failure with Airet. The first left picks fail; fault
# detection reports the servomotor, the knowledge is updated (its prior becomes 0.03), the left
# pick's E drops to ≈ 0.026 below idle's threshold, the left desire is declined and the right arm
# picks the box.
id: 4-B
title: Component failure (Airet)
framework: airet
robot: Tiago1
task: pick TomatoBox1
tree: ../trees/pick-left-then-right.xml
world: ../worlds/airlab/world-left-servomotor-fault.yaml
knowledge: [../ontology/airet.ttl, ../ontology/airet-constraints.ttl, ../worlds/airlab]
seed: 1
time_budget: 90
expect:
  result: success
  irrecoverable: false
  first_action: {task: pick, side: left, outcome: fail}
  last_action: {task: pick, side: right, gripper_type: ServoElectricGripper, outcome: success}
