# The AIR-lab retail store of the thesis (§5-1, case studies §5-2) as it truly is: the simulator's
# truth. The robot's beliefs about the same store are the ontology ABox (worlds/airlab/*.ttl);
# names are identical, dimensions agree with it. Format: docs/world.md.
airet_world: 1
name: airlab
seed: 20240601

locations:
  - {name: Home, position: [0.0, 0.0]}

# Place width/depth are usable, height is the free height above the surface, as in places.ttl.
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

robots:
  # Dual servo-electric grippers (cases 1, 3, 4). The left gripper is truly less reliable than
  # the right and overheats when used hard (thesis §5-1-1: the left side kept failing).
  - name: Tiago1
    start: Home
    mobile_base:
      name: MobileBaseTiago1
      speed: 0.5
      components:
        - {name: DriveTiago1, kind: drive}
    torso: {name: TorsoTiago1, reach_min: 0.40, reach_max: 1.50}
    arms:
      - name: LeftArmTiago1
        side: left
        payload: 2.0
        components:
          - {name: ServomotorLeftTiago1, kind: servomotor}
          - {name: HardwareControllerLeftTiago1, kind: hardware_controller}
          - {name: SoftwareControllerLeftTiago1, kind: software_controller}
          - {name: MechanicalPartsLeftTiago1, kind: mechanical_parts}
        gripper:
          name: ServoGripLeftTiago1
          type: servo_electric
          max_opening: 0.15
          payload: 1.5
          success_probability: 0.80
          overheat: {heat_per_grip: 1.0, cooling_per_second: 0.01, shutdown_at: 4.0, cooldown: 120}
      - name: RightArmTiago1
        side: right
        payload: 2.0
        components:
          - {name: ServomotorRightTiago1, kind: servomotor}
          - {name: HardwareControllerRightTiago1, kind: hardware_controller}
          - {name: SoftwareControllerRightTiago1, kind: software_controller}
          - {name: MechanicalPartsRightTiago1, kind: mechanical_parts}
        gripper:
          name: ServoGripRightTiago1
          type: servo_electric
          max_opening: 0.15
          payload: 1.5
          success_probability: 0.97
  # Vacuum gripper on the left arm, servo-electric on the right (case 2).
  - name: Tiago2
    start: Home
    mobile_base:
      name: MobileBaseTiago2
      speed: 0.5
      components:
        - {name: DriveTiago2, kind: drive}
    torso: {name: TorsoTiago2, reach_min: 0.40, reach_max: 1.50}
    arms:
      - name: LeftArmTiago2
        side: left
        payload: 2.0
        components:
          - {name: ServomotorLeftTiago2, kind: servomotor}
          - {name: HardwareControllerLeftTiago2, kind: hardware_controller}
          - {name: SoftwareControllerLeftTiago2, kind: software_controller}
          - {name: MechanicalPartsLeftTiago2, kind: mechanical_parts}
        gripper:
          name: VacuumGripTiago2
          type: vacuum
          min_contact_width: 0.04
          payload: 1.0
          holds_surfaces: [cardboard, plastic, glass]
          success_probability: 0.96
          components:
            - {name: VacuumPumpTiago2, kind: vacuum_pump}
      - name: RightArmTiago2
        side: right
        payload: 2.0
        components:
          - {name: ServomotorRightTiago2, kind: servomotor}
          - {name: HardwareControllerRightTiago2, kind: hardware_controller}
          - {name: SoftwareControllerRightTiago2, kind: software_controller}
          - {name: MechanicalPartsRightTiago2, kind: mechanical_parts}
        gripper:
          name: ServoGripRightTiago2
          type: servo_electric
          max_opening: 0.15
          payload: 1.5
          success_probability: 0.97

# Fault detection & isolation as the low-level controllers report it (faults may override).
detection: {delay: 10.0, failed_attempts: 2, confidence: 0.95}

rules:
  servo_too_wide_tip_probability: 1.0
  payload_slip_probability: 0.9
  vacuum_narrow_factor: 0.2
  vacuum_cylinder_factor: 0.6
  vacuum_porous_factor: 0.3
  place_success_probability: 0.99
  push_tip_probability: 0.05

durations: {pick: 6.0, place: 5.0, push: 4.0, align: 2.0, idle: 1.0, arm_stall: 3.0,
            base_settle: 1.0}

perception:
  noise: 0.0
