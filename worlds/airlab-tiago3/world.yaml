# Tiago3's additions to the AIR-lab store as they truly are (the simulator's truth); the robot's
# beliefs are the Turtle beside this file. The worked example of docs/ontology.md. It extends the
# AIR-lab world item by item (docs/world.md): ShelfD and PeanutButter1 are added to its places and
# products; the robots, given as a list, replace its robots whole, so Tiago3 is the only one.
# Check that both sides agree: airet sim check worlds/airlab-tiago3/world.yaml --kb ontology
#   --kb worlds/airlab-tiago3
airet_world: 1
extends: ../airlab/world.yaml
name: airlab-tiago3

places:
  merge:
    - name: ShelfD
      type: shelf
      position: [2.0, 0.5]
      width: 0.50
      height: 0.30
      depth: 0.40
      slots:
        - {name: ShelfD1, width: 0.25, height: 0.30, depth: 0.40, elevation: 0.50}
        - {name: ShelfD2, width: 0.25, height: 0.30, depth: 0.40, elevation: 0.50}

products:
  merge:
    - {name: PeanutButter1, shape: cylinder, diameter: 0.08, height: 0.11, mass: 0.55,
       material: glass, slot: ShelfD1}

robots:
  # Servo-electric gripper on the left arm, vacuum on the right: Tiago2 mirrored.
  - name: Tiago3
    start: Home
    mobile_base:
      name: MobileBaseTiago3
      speed: 0.5
      components:
        - {name: DriveTiago3, kind: drive}
    torso: {name: TorsoTiago3, reach_min: 0.40, reach_max: 1.50}
    arms:
      - name: RightArmTiago3
        side: right
        payload: 2.0
        components:
          - {name: ServomotorRightTiago3, kind: servomotor}
          - {name: HardwareControllerRightTiago3, kind: hardware_controller}
          - {name: SoftwareControllerRightTiago3, kind: software_controller}
          - {name: MechanicalPartsRightTiago3, kind: mechanical_parts}
        gripper:
          name: VacuumGripTiago3
          type: vacuum
          min_contact_width: 0.04
          payload: 1.0
          holds_surfaces: [cardboard, plastic, glass]
          success_probability: 0.96
          components:
            - {name: VacuumPumpTiago3, kind: vacuum_pump}
      - name: LeftArmTiago3
        side: left
        payload: 2.0
        components:
          - {name: ServomotorLeftTiago3, kind: servomotor}
          - {name: HardwareControllerLeftTiago3, kind: hardware_controller}
          - {name: SoftwareControllerLeftTiago3, kind: software_controller}
          - {name: MechanicalPartsLeftTiago3, kind: mechanical_parts}
        gripper:
          name: ServoGripLeftTiago3
          type: servo_electric
          max_opening: 0.15
          payload: 1.5
          success_probability: 0.97
