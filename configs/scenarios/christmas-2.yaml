description: five threats, the largest right across the direct line
mode: safe
terrain: {type: dem, file: ../../../shared/data/ChrismasTerrain.tif}
start: [600, 600, 150]
goal: [4600, 3800, 150]
nodes: 12
altitude: {min: 100, max: 200}
threats:
  - {x: 2600, y: 2200, radius: 450}
  - {x: 1500, y: 2500, radius: 300}
  - {x: 3500, y: 1500, radius: 350}
  - {x: 3000, y: 3400, radius: 250}
  - {x: 4200, y: 2700, radius: 300}
cost: {drone_size: 1, danger_distance: 50, ground_clearance: 10}
