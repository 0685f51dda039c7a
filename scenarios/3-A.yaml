# Case study 3, scenario 3-A (thesis §5-2-3): both servo-electric grippers of Tiago1 can pick the
# yoghurt bottle, but the left one has failed more often (a lower prior): Airet prefers the right.
id: 3-A
title: Controller preference (Airet)
framework: airet
robot: Tiago1
task: pick YoghurtBottle1
tree: ../trees/pick.xml
world: ../worlds/airlab/world.yaml
knowledge: [../ontology/airet.ttl, ../ontology/airet-constraints.ttl, ../worlds/airlab]
seed: 1
time_budget: 90
expect:
  result: success
  irrecoverable: false
  first_action: {task: pick, side: right, gripper_type: ServoElectricGripper}
  last_action: {task: pick, side: right, outcome: success}
