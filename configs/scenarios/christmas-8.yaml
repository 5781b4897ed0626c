# Scenario 8, the hardest: the second area with a barrier of seven threats across the map from
# edge to edge whose one pass, 60 px clear, lies 131-191 px south-west of the straight line
# (infeasible), and five more threats on both sides of it.
# Positions in DEM pixels (x = column, y = row from the north, 1-based) and heights in metres
# above the ground, as in the public code (christmas-ref). The problem parameter mode: safe (or
# --mode safe) runs the same file in the safe cost, in metres (docs/cost-model.md).
description: second area, a barrier with one narrow pass and clutter, the hardest (infeasible)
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
  - {x: 402, y: 511, radius: 130}
  - {x: 518, y: 387, radius: 110}
  - {x: 621, y: 277, radius: 110}
  - {x: 723, y: 167, radius: 110}
  - {x: 825, y: 57, radius: 110}
  - {x: 210, y: 717, radius: 90}
  - {x: 96, y: 840, radius: 100}
  - {x: 284, y: 250, radius: 70}
  - {x: 113, y: 433, radius: 80}
  - {x: 466, y: 132, radius: 60}
  - {x: 724, y: 632, radius: 70}
  - {x: 348, y: 911, radius: 60}
