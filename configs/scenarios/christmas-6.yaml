description: the rugged south-west, low, among towers whose tops can be overflown only in places
mode: safe
terrain: {type: dem, file: ../../../shared/data/ChrismasTerrain.tif}
start: [300, 2600, 60]
goal: [3600, 300, 60]
nodes: 12
altitude: {min: 30, max: 120}
threats:
  - {x: 1000, y: 2000, radius: 300, height: 60}
  - {x: 1700, y: 1600, radius: 350}
  - {x: 1400, y: 800, radius: 250, height: 40}
  - {x: 2400, y: 1200, radius: 300, height: 150}
  - {x: 2700, y: 400, radius: 250, height: 50}
  - {x: 2200, y: 2300, radius: 250}
cost: {drone_size: 1, danger_distance: 50, ground_clearance: 25}
