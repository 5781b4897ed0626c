description: two walls with narrow gaps on opposite sides of the direct line, a zigzag
mode: safe
terrain: {type: synthetic, seed: 4, width: 5000, depth: 5000, resolution: 10}
start: [300, 2500, 150]
goal: [4700, 2500, 150]
nodes: 12
altitude: {min: 100, max: 200}
threats:
  # Each wall is closed at both map edges (neighbouring collision zones overlap) and has one
  # gap, its collision zones 300 m apart. First wall at x = 1600, gap near y = 3000.
  - {x: 1600, y: -301, radius: 350}
  - {x: 1600, y: 399, radius: 350}
  - {x: 1600, y: 1099, radius: 350}
  - {x: 1600, y: 1799, radius: 350}
  - {x: 1600, y: 2499, radius: 350}
  - {x: 1600, y: 3501, radius: 350}
  - {x: 1600, y: 4201, radius: 350}
  - {x: 1600, y: 4901, radius: 350}
  # Second wall at x = 3300, gap near y = 2000.
  - {x: 3300, y: 99, radius: 350}
  - {x: 3300, y: 799, radius: 350}
  - {x: 3300, y: 1499, radius: 350}
  - {x: 3300, y: 2501, radius: 350}
  - {x: 3300, y: 3201, radius: 350}
  - {x: 3300, y: 3901, radius: 350}
  - {x: 3300, y: 4601, radius: 350}
  - {x: 3300, y: 5301, radius: 350}
cost: {drone_size: 1, danger_distance: 50, ground_clearance: 10}
