# Scenario 5: the second area, from the western edge of the plateau down to the southern lowland
# and its valleys (longer than the first); seven threats beside the straight line, which stays
# feasible, 29 px clear of every collision zone.
# Positions in DEM pixels (x = column, y = row from the north, 1-based) and heights in metres
# above the ground, as in the public code (christmas-ref). The problem parameter mode: safe (or
# --mode safe) runs the same file in the safe cost, in metres (docs/cost-model.md).
description: second area, seven threats beside a feasible straight line, down to the lowland
mode: reference
units: pixel
terrain:
  type: dem
  file: ../../../shared/data/ChrismasTerrain.tif
start: [15, 150, 150]
goal: [790, 872, 150]
nodes: 12
altitude: {min: 100, max: 200}
threats:
  - {x: 56, y: 339, radius: 80}
  - {x: 329, y: 279, radius: 90}
  - {x: 296, y: 548, radius: 70}
  - {x: 569, y: 488, radius: 100}
  - {x: 514, y: 779, radius: 90}
  - {x: 787, y: 719, radius: 70}
  - {x: 627, y: 270, radius: 80}
