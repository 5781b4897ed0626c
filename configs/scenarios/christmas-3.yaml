# Scenario 3: the first area with a barrier of nine threats across the map from edge to edge and
# one narrow pass, 60 px clear, 166-226 px north-east of the straight line (infeasible): the path
# must find the pass and thread it. Two more threats stand before and after the barrier.
# Positions in DEM pixels (x = column, y = row from the north, 1-based) and heights in metres
# above the ground, as in the public code (christmas-ref). The problem parameter mode: safe (or
# --mode safe) runs the same file in the safe cost, in metres (docs/cost-model.md).
description: a barrier across the map with one narrow pass off the straight line (infeasible)
mode: reference
units: pixel
terrain:
  type: dem
  file: ../../../shared/data/ChrismasTerrain.tif
start: [200, 100, 150]
goal: [800, 800, 150]
nodes: 12
altitude: {min: 100, max: 200}
threats:
  - {x: 500, y: 450, radius: 165}
  - {x: 348, y: 580, radius: 110}
  - {x: 234, y: 678, radius: 110}
  - {x: 120, y: 775, radius: 110}
  - {x: 6, y: 873, radius: 110}
  - {x: 725, y: 257, radius: 70}
  - {x: 826, y: 170, radius: 90}
  - {x: 948, y: 66, radius: 90}
  - {x: 1062, y: -32, radius: 90}
  - {x: 259, y: 353, radius: 60}
  - {x: 767, y: 561, radius: 60}
