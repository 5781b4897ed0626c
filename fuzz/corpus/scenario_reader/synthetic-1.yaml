# Built-in synthetic terrain (no file needed): hills, ridges and valleys drawn from the seed.
# Positions in metres, x east and y north from the south-west corner (docs/scenarios.md).
description: rolling hills and three threats away from the direct line; the quick first run
mode: safe
terrain: {type: synthetic, seed: 1, width: 5000, depth: 5000, resolution: 10}
start: [500, 500, 150]
goal: [4500, 4500, 150]
nodes: 12
altitude: {min: 100, max: 200}
threats:
  - {x: 1500, y: 2700, radius: 300}
  - {x: 3200, y: 1600, radius: 350}
  - {x: 3100, y: 4000, radius: 250}
cost: {drone_size: 1, danger_distance: 50, ground_clearance: 10}
