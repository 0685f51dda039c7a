# A user's scenario for the worked example store (docs/scenarios.md, "Your own scenarios"): Tiago3
# carries its vacuum gripper on the right. CerealBox1 (0.20 m) is too wide for the left servo
# gripper (0.15 m), so Airet picks with the right vacuum gripper, as Tiago2 does with its left.
id: T3-A
title: The vacuum gripper on the other side (Airet)
framework: airet
robot: Tiago3
task: pick CerealBox1
tree: ../../../trees/pick.xml
world: ../world.yaml
knowledge: [../../../ontology/airet.ttl, ../../../ontology/airet-constraints.ttl, ..]
seed: 1
time_budget: 90
expect:
  result: success
  irrecoverable: false
  first_action: {task: pick, side: right, gripper_type: VacuumGripper}
  last_action: {task: pick, side: right, gripper_type: VacuumGripper, outcome: success}
