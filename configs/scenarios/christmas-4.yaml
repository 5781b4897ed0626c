# Scenario 4: the first area with two barriers across the straight line (infeasible), each closed
# towards one map edge; the first has a 78 px pass just south-west of the line, the second one
# just north-east of it (the long way round each barrier's far end is open too): a zigzag with
# sharp turns in between.
# Positions in DEM pixels (x = column, y = row from the north, 1-based) and heights in metres
# above the ground, as in the public code (christmas-ref). The problem parameter mode: safe (or
# --mode safe) runs the same file in the safe cost, in metres (docs/cost-model.md).
description: two barriers with passes on opposite sides of the straight line, a zigzag (infeasible)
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
  - {x: 432, y: 302, radius: 85}
  - {x: 569, y: 185, radius: 100}
  - {x: 717, y: 58, radius: 100}
  - {x: 246, y: 461, radius: 80}
  - {x: 568, y: 598, radius: 85}
  - {x: 431, y: 715, radius: 100}
  - {x: 283, y: 842, radius: 100}
  - {x: 754, y: 439, radius: 80}
