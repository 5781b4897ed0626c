# Scenario 1 of the christmas series (reference mode, pixels): the public SPSO code's model
# (duongpm/SPSO, CreateModel.m) exactly, the same content as christmas-ref. Six threats; two of
# them cut the straight start-goal line (it is infeasible), so a short detour is needed.
# Positions in DEM pixels (x = column, y = row from the north, 1-based) and heights in metres
# above the ground, as in the public code (christmas-ref). The problem parameter mode: safe (or
# --mode safe) runs the same file in the safe cost, in metres (docs/cost-model.md).
description: the public code's model (six threats, a short detour); the easy start of the series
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
  - {x: 400, y: 500, radius: 80}
  - {x: 600, y: 200, radius: 70}
  - {x: 500, y: 350, radius: 80}
  - {x: 350, y: 200, radius: 70}
  - {x: 700, y: 550, radius: 70}
  - {x: 650, y: 750, radius: 80}
