description: the whole island corner to corner through a field of eleven threats of mixed size
mode: safe
terrain: {type: dem, file: ../../../shared/data/ChrismasTerrain.tif}
start: [300, 4100, 150]
goal: [4900, 300, 150]
nodes: 12
altitude: {min: 100, max: 200}
threats:
  - {x: 1100, y: 3400, radius: 300}
  - {x: 1900, y: 3700, radius: 250}
  - {x: 1700, y: 2700, radius: 350}
  - {x: 2600, y: 3000, radius: 300}
  - {x: 2500, y: 2000, radius: 400}
  - {x: 3300, y: 2300, radius: 250}
  - {x: 1500, y: 1500, radius: 300}
  - {x: 3300, y: 1300, radius: 350}
  - {x: 4200, y: 1800, radius: 300}
  - {x: 3900, y: 700, radius: 250}
  - {x: 4300, y: 3200, radius: 300}
cost: {drone_size: 1, danger_distance: 50, ground_clearance: 10}
