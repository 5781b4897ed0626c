description: the hardest - steep high terrain flown low, a diagonal wall with one narrow gap, clutter
mode: safe
terrain: {type: synthetic, seed: 8, width: 5000, depth: 5000, resolution: 10, relief: 600}
start: [300, 300, 50]
goal: [4700, 4700, 50]
nodes: 12
altitude: {min: 30, max: 100}
threats:
  # A wall from the north-west corner to the south-east corner (neighbouring collision zones
  # overlap); its one gap, collision zones 126 m apart, is near (2100, 2900).
  - {x: 300, y: 4700, radius: 360}
  - {x: 800, y: 4200, radius: 360}
  - {x: 1300, y: 3700, radius: 360}
  - {x: 1800, y: 3200, radius: 360}
  - {x: 2400, y: 2600, radius: 360}
  - {x: 2900, y: 2100, radius: 360}
  - {x: 3400, y: 1600, radius: 360}
  - {x: 3900, y: 1100, radius: 360}
  - {x: 4400, y: 600, radius: 360}
  - {x: 4900, y: 100, radius: 360}
  # Clutter on both sides.
  - {x: 1200, y: 1600, radius: 300}
  - {x: 2000, y: 900, radius: 250}
  - {x: 3000, y: 3700, radius: 300}
  - {x: 3900, y: 3000, radius: 300}
  - {x: 3600, y: 4300, radius: 250}
cost: {drone_size: 1, danger_distance: 50, ground_clearance: 15}
