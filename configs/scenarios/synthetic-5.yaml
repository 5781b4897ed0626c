description: steep, high relief (600 m) flown low, 30-80 m above ground, past four threats
mode: safe
terrain: {type: synthetic, seed: 5, width: 5000, depth: 5000, resolution: 10, relief: 600}
start: [500, 500, 50]
goal: [4500, 4500, 50]
nodes: 12
altitude: {min: 30, max: 80}
threats:
  - {x: 1500, y: 1900, radius: 300}
  - {x: 2600, y: 1500, radius: 300}
  - {x: 2300, y: 3200, radius: 350}
  - {x: 3600, y: 3000, radius: 300}
cost: {drone_size: 1, danger_distance: 50, ground_clearance: 15}
