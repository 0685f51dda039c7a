# Case study 1, scenario 1-B: the same ill-posed task with Airet. The reasoner finds that the box
# breaks the MaxGripWidth constraint of both servo-electric grippers, both picks get E ≈ 0, and
# active inference keeps the robot idle: the task is declined, the box stays upright.
id: 1-B
title: Ill-posed task (Airet)
framework: airet
robot: Tiago1
task: pick CerealBox1
tree: ../trees/pick.xml
world: ../worlds/airlab/world.yaml
knowledge: [../ontology/airet.ttl, ../ontology/airet-constraints.ttl, ../worlds/airlab]
seed: 1
time_budget: 90
expect:
  result: fail
  irrecoverable: false
  first_action: {task: idle}
  last_action: {task: idle}
