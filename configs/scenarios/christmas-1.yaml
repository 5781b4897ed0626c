# Christmas Island DEM (5 m pixels, 5220 m x 4390 m). Positions in metres in the map frame:
# x east and y north from the centre of the DEM's south-west pixel (docs/scenarios.md).
description: three threats, all away from the direct line; the easy start of the series
mode: safe
terrain: {type: dem, file: ../../../shared/data/ChrismasTerrain.tif}
start: [600, 600, 150]
goal: [4600, 3800, 150]
nodes: 12
altitude: {min: 100, max: 200}
threats:
  - {x: 1500, y: 2500, radius: 300}
  - {x: 3500, y: 1500, radius: 350}
  - {x: 3000, y: 3400, radius: 250}
cost: {drone_size: 1, danger_distance: 50, ground_clearance: 10}
