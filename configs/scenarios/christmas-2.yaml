# Scenario 2: the first area (the public code's start and goal) with nine threats that line a
# corridor along the straight start-goal line, 14 px clear of every collision zone: the straight
# line is feasible (just outside the danger bands) and any wider detour costs more.
# Positions in DEM pixels (x = column, y = row from the north, 1-based) and heights in metres
# above the ground, as in the public code (christmas-ref). The problem parameter mode: safe (or
# --mode safe) runs the same file in the safe cost, in metres (docs/cost-model.md).
description: nine threats lining a narrow corridor along the straight line (feasible)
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
  - {x: 225, y: 276, radius: 80}
  - {x: 390, y: 161, radius: 90}
  - {x: 339, y: 416, radius: 85}
  - {x: 643, y: 248, radius: 70}
  - {x: 582, y: 392, radius: 85}
  - {x: 494, y: 612, radius: 95}
  - {x: 728, y: 570, radius: 80}
  - {x: 631, y: 771, radius: 80}
  - {x: 167, y: 523, radius: 70}
