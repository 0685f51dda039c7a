# The stocking demo (`airet demo`): the products wait on a long table; Tiago1 moves them to their
# shelves. Its right servomotor breaks on its third use (the second pick), so the robot must
# adapt to the left arm midway; CerealBox1 is too wide for both servo-electric grippers and must
# be declined without touching it. Everything else is the AIR-lab store of world.yaml.
airet_world: 1
extends: world.yaml
places:
  - name: ShelfA
    type: shelf
    position: [3.0, 1.0]
    width: 1.0
    height: 1.8
    depth: 0.4
    slots:
      - {name: ShelfA1, width: 0.25, height: 0.35, depth: 0.40, elevation: 0.80}
      - {name: ShelfA2, width: 0.25, height: 0.35, depth: 0.40, elevation: 0.80}
      - {name: ShelfA3, width: 0.25, height: 0.35, depth: 0.40, elevation: 1.20}
  - name: ShelfB
    type: shelf
    position: [3.0, -1.0]
    width: 1.0
    height: 1.8
    depth: 0.4
    slots:
      - {name: ShelfB1, width: 0.25, height: 0.35, depth: 0.40, elevation: 0.80}
      - {name: ShelfB2, width: 0.25, height: 0.35, depth: 0.40, elevation: 0.80}
      - {name: ShelfB3, width: 0.25, height: 0.35, depth: 0.40, elevation: 1.20}
  - name: ShelfC
    type: shelf
    position: [5.0, 1.0]
    width: 1.0
    height: 1.8
    depth: 0.4
    slots:
      - {name: ShelfC1, width: 0.25, height: 0.35, depth: 0.40, elevation: 0.80}
      - {name: ShelfC2, width: 0.25, height: 0.35, depth: 0.40, elevation: 0.80}
      - {name: ShelfC3, width: 0.25, height: 0.35, depth: 0.40, elevation: 1.20}
  - name: Table1
    type: table
    position: [1.0, 2.0]
    width: 2.4
    height: 0.75
    depth: 0.6
    slots:
      - {name: Table1Spot1, width: 0.30, height: 0.60, depth: 0.40, elevation: 0.75}
      - {name: Table1Spot2, width: 0.30, height: 0.60, depth: 0.40, elevation: 0.75}
      - {name: Table1Spot3, width: 0.30, height: 0.60, depth: 0.40, elevation: 0.75}
      - {name: Table1Spot4, width: 0.30, height: 0.60, depth: 0.40, elevation: 0.75}
      - {name: Table1Spot5, width: 0.30, height: 0.60, depth: 0.40, elevation: 0.75}
      - {name: Table1Spot6, width: 0.30, height: 0.60, depth: 0.40, elevation: 0.75}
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
  - {name: Hagelslag1, shape: box, width: 0.09, depth: 0.05, height: 0.16, mass: 0.40,
     material: cardboard, slot: Table1Spot1}
  - {name: TomatoBox1, shape: box, width: 0.10, depth: 0.06, height: 0.15, mass: 0.40,
     material: cardboard, slot: Table1Spot2}
  - {name: CerealBox1, shape: box, width: 0.20, depth: 0.07, height: 0.30, mass: 0.50,
     material: cardboard, slot: Table1Spot3}
  - {name: YoghurtBottle1, shape: cylinder, diameter: 0.07, height: 0.18, mass: 0.50,
     material: plastic, slot: Table1Spot4}
  - {name: TeaBox1, shape: box, width: 0.14, depth: 0.07, height: 0.08, mass: 0.10,
     material: cardboard, slot: Table1Spot5}
faults:
  - component: ServomotorRightTiago1
    at_use: 3
    detection: {failed_attempts: 1, confidence: 0.95}
