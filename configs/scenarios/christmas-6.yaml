# Scenario 6: the second area with ten threats lining the straight line on both sides, 9-11 px
# clear of their collision zones: the straight line is feasible but grazes the danger bands,
# and wider detours cost more.
# Positions in DEM pixels (x = column, y = row from the north, 1-based) and heights in metres
# above the ground, as in the public code (christmas-ref). The problem parameter mode: safe (or
# --mode safe) runs the same file in the safe cost, in metres (docs/cost-model.md).
description: second area, ten threats, the straight line just threads a narrow corridor (feasible)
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
  - {x: 40, y: 310, radius: 80}
  - {x: 277, y: 257, radius: 80}
  - {x: 245, y: 494, radius: 85}
  - {x: 465, y: 444, radius: 80}
  - {x: 424, y: 674, radius: 95}
  - {x: 661, y: 622, radius: 85}
  - {x: 629, y: 859, radius: 80}
  - {x: 516, y: 234, radius: 90}
  - {x: 353, y: 875, radius: 90}
  - {x: 826, y: 755, radius: 50}
