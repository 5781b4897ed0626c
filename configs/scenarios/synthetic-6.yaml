description: steep terrain, low flight among towers of various heights, some overflyable
mode: safe
terrain: {type: synthetic, seed: 6, width: 5000, depth: 5000, resolution: 10, relief: 500}
start: [400, 4600, 60]
goal: [4600, 400, 60]
nodes: 12
altitude: {min: 30, max: 120}
threats:
  - {x: 1300, y: 3700, radius: 300, height: 60}
  - {x: 2100, y: 3000, radius: 350}
  - {x: 2800, y: 2300, radius: 300, height: 200}
  - {x: 1800, y: 1800, radius: 300, height: 40}
  - {x: 3500, y: 1500, radius: 300, height: 50}
  - {x: 3000, y: 3600, radius: 300}
  - {x: 3900, y: 2800, radius: 250, height: 80}
cost: {drone_size: 1, danger_distance: 50, ground_clearance: 15}
