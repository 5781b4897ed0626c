description: two walls with narrow gaps on opposite sides of the direct line, a zigzag
mode: safe
terrain: {type: dem, file: ../../../shared/data/ChrismasTerrain.tif}
start: [400, 2200, 150]
goal: [4800, 2200, 150]
nodes: 12
altitude: {min: 100, max: 200}
threats:
  # Each wall is closed at both map edges (neighbouring collision zones overlap) and has one
  # gap, its collision zones 300 m apart. First wall at x = 1600, gap near y = 2700.
  - {x: 1600, y: 99, radius: 350}
  - {x: 1600, y: 799, radius: 350}
  - {x: 1600, y: 1499, radius: 350}
  - {x: 1600, y: 2199, radius: 350}
  - {x: 1600, y: 3201, radius: 350}
  - {x: 1600, y: 3901, radius: 350}
  - {x: 1600, y: 4601, radius: 350}
  # Second wall at x = 3300, gap near y = 1700.
  - {x: 3300, y: -201, radius: 350}
  - {x: 3300, y: 499, radius: 350}
  - {x: 3300, y: 1199, radius: 350}
  - {x: 3300, y: 2201, radius: 350}
  - {x: 3300, y: 2901, radius: 350}
  - {x: 3300, y: 3601, radius: 350}
  - {x: 3300, y: 4301, radius: 350}
cost: {drone_size: 1, danger_distance: 50, ground_clearance: 10}
