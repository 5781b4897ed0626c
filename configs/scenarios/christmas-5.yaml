description: the rugged south-west, flown low (30-80 m above ground) past four threats
mode: safe
terrain: {type: dem, file: ../../../shared/data/ChrismasTerrain.tif}
start: [300, 300, 50]
goal: [3300, 2300, 50]
nodes: 12
altitude: {min: 30, max: 80}
threats:
  - {x: 1100, y: 1100, radius: 250}
  - {x: 2000, y: 700, radius: 300}
  - {x: 1900, y: 1800, radius: 300}
  - {x: 2800, y: 1500, radius: 250}
cost: {drone_size: 1, danger_distance: 50, ground_clearance: 25}
