description: a wall of six threats across the map whose one gap (150 m clear) is off the direct line
mode: safe
terrain: {type: dem, file: ../../../shared/data/ChrismasTerrain.tif}
start: [500, 2200, 150]
goal: [4700, 2200, 150]
nodes: 12
altitude: {min: 100, max: 200}
threats:
  # The wall at x = 2600, closed at both map edges; its gap is near y = 2875, 675 m north of the
  # direct line (collision zones 148 m apart, danger zones 46 m apart).
  - {x: 2600, y: 350, radius: 350}
  - {x: 2600, y: 1050, radius: 350}
  - {x: 2600, y: 1750, radius: 350}
  - {x: 2600, y: 2450, radius: 350}
  - {x: 2600, y: 3300, radius: 350}
  - {x: 2600, y: 4000, radius: 400}
  - {x: 1400, y: 1500, radius: 250}
  - {x: 3800, y: 2900, radius: 250}
cost: {drone_size: 1, danger_distance: 50, ground_clearance: 10}
