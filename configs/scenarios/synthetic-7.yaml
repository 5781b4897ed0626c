description: a large 10 km x 8 km map, corner to corner through fourteen threats, 22 nodes
mode: safe
terrain: {type: synthetic, seed: 7, width: 10000, depth: 8000, resolution: 20, relief: 400}
start: [500, 500, 150]
goal: [9500, 7500, 150]
nodes: 22
altitude: {min: 100, max: 200}
threats:
  - {x: 1800, y: 1000, radius: 400}
  - {x: 1500, y: 2600, radius: 500}
  - {x: 3000, y: 2200, radius: 450}
  - {x: 3300, y: 3900, radius: 500}
  - {x: 2400, y: 5200, radius: 400}
  - {x: 4700, y: 3100, radius: 450}
  - {x: 4600, y: 1300, radius: 400}
  - {x: 5300, y: 4900, radius: 500}
  - {x: 6300, y: 3500, radius: 400}
  - {x: 6600, y: 6100, radius: 450}
  - {x: 7300, y: 4800, radius: 400}
  - {x: 8200, y: 6300, radius: 350}
  - {x: 8000, y: 3000, radius: 450}
  - {x: 4400, y: 6600, radius: 400}
cost: {drone_size: 1, danger_distance: 50, ground_clearance: 10}
