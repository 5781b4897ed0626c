# The public SPSO code's model (duongpm/SPSO, CreateModel.m), exactly: the reference for parity.
# Positions are in DEM pixels (x = column, y = row from the north, both 1-based) as that code
# uses them; heights in metres above the ground. The code also gives each threat a height
# (100, 150, 150, 150, 150, 150) that its cost never uses: they are left out here.
description: the public code's model on Christmas Island (reference mode)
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
