description: the hardest - low flight over the rugged west, narrow gaps between thirteen threats
mode: safe
terrain: {type: dem, file: ../../../shared/data/ChrismasTerrain.tif}
start: [300, 400, 50]
goal: [4900, 3900, 50]
nodes: 12
altitude: {min: 30, max: 100}
threats:
  - {x: 1000, y: 300, radius: 250}
  - {x: 800, y: 1300, radius: 300}
  - {x: 1500, y: 900, radius: 250}
  - {x: 1700, y: 1900, radius: 350}
  - {x: 2300, y: 1200, radius: 300}
  - {x: 2500, y: 2300, radius: 300}
  - {x: 2100, y: 3000, radius: 300}
  - {x: 3100, y: 1900, radius: 300}
  - {x: 3200, y: 2900, radius: 350}
  - {x: 3000, y: 3900, radius: 300}
  - {x: 3900, y: 2500, radius: 300}
  - {x: 4100, y: 3500, radius: 250}
  - {x: 4500, y: 1800, radius: 300}
cost: {drone_size: 1, danger_distance: 50, ground_clearance: 25}
