description: a wall of threats across the map with one narrow gap, 1 km off the direct line
mode: safe
terrain: {type: synthetic, seed: 3, width: 5000, depth: 5000, resolution: 10}
start: [400, 2500, 150]
goal: [4600, 2500, 150]
nodes: 12
altitude: {min: 100, max: 200}
threats:
  # The wall at x = 2500, closed at both edges; its gap (collision zones 150 m apart) is near
  # y = 1426.
  - {x: 2500, y: 300, radius: 350}
  - {x: 2500, y: 1000, radius: 350}
  - {x: 2500, y: 1852, radius: 350}
  - {x: 2500, y: 2552, radius: 350}
  - {x: 2500, y: 3252, radius: 350}
  - {x: 2500, y: 3952, radius: 350}
  - {x: 2500, y: 4652, radius: 350}
  - {x: 1300, y: 3300, radius: 300}
  - {x: 3700, y: 3400, radius: 250}
cost: {drone_size: 1, danger_distance: 50, ground_clearance: 10}
