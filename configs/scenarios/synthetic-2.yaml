description: five threats, the largest across the direct line
mode: safe
terrain: {type: synthetic, seed: 2, width: 5000, depth: 5000, resolution: 10}
start: [500, 500, 150]
goal: [4500, 4500, 150]
nodes: 12
altitude: {min: 100, max: 200}
threats:
  - {x: 2500, y: 2500, radius: 500}
  - {x: 1300, y: 2600, radius: 300}
  - {x: 2900, y: 1200, radius: 350}
  - {x: 3500, y: 3600, radius: 300}
  - {x: 1800, y: 4000, radius: 300}
cost: {drone_size: 1, danger_distance: 50, ground_clearance: 10}
