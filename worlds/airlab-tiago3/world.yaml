# Tiago3's additions to the AIR-lab store as they truly are (the simulator's truth); the robot's
# beliefs are the Turtle beside this file. The worked example of docs/ontology.md. Each section
# given here replaces the AIR-lab world's whole section (docs/world.md), so places and products
# restate the AIR-lab ones before adding ShelfD and PeanutButter1; the robots are Tiago3 alone.
# Check that both sides agree: airet sim check worlds/airlab-tiago3/world.yaml --kb ontology
#   --kb worlds/airlab-tiago3
airet_world: 1
extends: ../airlab/world.yaml
name: airlab-tiago3

places:
  - name: ShelfA
    type: shelf
    position: [3.0, 1.0]
    width: 1.0
    height: 0.35
    depth: 0.40
    slots:
      - {name: ShelfA1, width: 0.25, height: 0.35, depth: 0.40, elevation: 0.80}
      - {name: ShelfA2, width: 0.25, height: 0.35, depth: 0.40, elevation: 0.80}
      - {name: ShelfA3, width: 0.25, height: 0.35, depth: 0.40, elevation: 1.20}
  - name: ShelfB
    type: shelf
    position: [3.0, -1.0]
    width: 1.0
    height: 0.35
    depth: 0.40
    slots:
      - {name: ShelfB1, width: 0.25, height: 0.35, depth: 0.40, elevation: 0.80}
      - {name: ShelfB2, width: 0.25, height: 0.35, depth: 0.40, elevation: 0.80}
      - {name: ShelfB3, width: 0.25, height: 0.35, depth: 0.40, elevation: 1.20}
  - name: ShelfC
    type: shelf
    position: [5.0, 1.0]
    width: 1.0
    height: 0.35
    depth: 0.40
    slots:
      - {name: ShelfC1, width: 0.25, height: 0.35, depth: 0.40, elevation: 0.80}
      - {name: ShelfC2, width: 0.25, height: 0.35, depth: 0.40, elevation: 0.80}
      - {name: ShelfC3, width: 0.25, height: 0.35, depth: 0.40, elevation: 1.20}
  - name: Table1
    type: table
    position: [1.0, 2.0]
    width: 1.2
    height: 0.60
    depth: 0.60
    slots:
      - {name: Table1Spot1, width: 0.30, height: 0.60, depth: 0.40, elevation: 0.75}
      - {name: Table1Spot2, width: 0.30, height: 0.60, depth: 0.40, elevation: 0.75}
      - {name: Table1Spot3, width: 0.30, height: 0.60, depth: 0.40, elevation: 0.75}
  - name: Basket1
    type: basket
    position: [1.0, -2.0]
    width: 0.45
    height: 0.25
    depth: 0.35
    slots:
      - {name: Basket1Spot1, width: 0.22, height: 0.25, depth: 0.35, elevation: 0.60}
      - {name: Basket1Spot2, width: 0.22, height: 0.25, depth: 0.35, elevation: 0.60}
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
  - {name: CerealBox1, shape: box, width: 0.20, depth: 0.07, height: 0.30, mass: 0.50,
     material: cardboard, slot: ShelfA1}
  - {name: TomatoBox1, shape: box, width: 0.10, depth: 0.06, height: 0.15, mass: 0.40,
     material: cardboard, slot: ShelfB1}
  - {name: YoghurtBottle1, shape: cylinder, diameter: 0.07, height: 0.18, mass: 0.50,
     material: plastic, slot: ShelfC1}
  - {name: Hagelslag1, shape: box, width: 0.09, depth: 0.05, height: 0.16, mass: 0.40,
     material: cardboard, slot: Table1Spot1}
  - {name: TeaBox1, shape: box, width: 0.14, depth: 0.07, height: 0.08, mass: 0.10,
     material: cardboard, slot: Table1Spot2}
  - {name: Milk1, shape: box, width: 0.07, depth: 0.07, height: 0.20, mass: 1.05,
     material: cardboard, slot: ShelfA2}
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
