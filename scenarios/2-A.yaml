# Case study 2, scenario 2-A (thesis §5-2-2): Tiago2 has a vacuum gripper on the left arm. The
# servo-electric pick is infeasible, the vacuum pick feasible with E ≈ 0.877: Airet picks with the
# left vacuum gripper and succeeds.
id: 2-A
title: Choosing the suitable gripper (Airet)
framework: airet
robot: Tiago2
task: pick CerealBox1
tree: ../trees/pick.xml
world: ../worlds/airlab/world.yaml
knowledge: [../ontology/airet.ttl, ../ontology/airet-constraints.ttl, ../worlds/airlab]
seed: 1
time_budget: 90
expect:
  result: success
  irrecoverable: false
  first_action: {task: pick, side: left, gripper_type: VacuumGripper}
  last_action: {task: pick, side: left, gripper_type: VacuumGripper, outcome: success}
