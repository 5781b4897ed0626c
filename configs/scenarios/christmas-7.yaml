# Scenario 7: the second area, a field of eleven threats of mixed size in three staggered rows
# across the straight line (infeasible): corridors 33-113 px clear, many routes and local optima.
# Positions in DEM pixels (x = column, y = row from the north, 1-based) and heights in metres
# above the ground, as in the public code (christmas-ref). The problem parameter mode: safe (or
# --mode safe) runs the same file in the safe cost, in metres (docs/cost-model.md).
description: second area, a field of eleven threats across the straight line, many corridors (infeasible)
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
  - {x: 222, y: 316, radius: 80}
  - {x: 79, y: 470, radius: 70}
  - {x: 372, y: 155, radius: 70}
  - {x: 382, y: 533, radius: 85}
  - {x: 518, y: 387, radius: 80}
  - {x: 198, y: 731, radius: 70}
  - {x: 662, y: 233, radius: 70}
  - {x: 603, y: 684, radius: 95}
  - {x: 446, y: 852, radius: 75}
  - {x: 767, y: 509, radius: 75}
  - {x: 610, y: 910, radius: 60}
