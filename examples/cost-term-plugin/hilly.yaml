# synthetic-1's hills with the plugin's climb-energy term: climbing is charged 2 per metre on top
# of the paper's four terms, and more than 600 m of climb in all is infeasible.
#   starling --plugin build/libclimb_energy.so plan hilly.yaml
description: rolling hills, three threats, and the energy of climbing (cost-term plugin)
mode: safe
terrain: {type: synthetic, seed: 1, width: 5000, depth: 5000, resolution: 10}
start: [500, 500, 150]
goal: [4500, 4500, 150]
nodes: 12
altitude: {min: 100, max: 200}
threats:
  - {x: 1500, y: 2700, radius: 300}
  - {x: 3200, y: 1600, radius: 350}
  - {x: 3100, y: 4000, radius: 250}
cost:
  drone_size: 1
  danger_distance: 50
  ground_clearance: 10
  terms:
    - {name: climb-energy, max_climb: 600}
  weights: {length: 5, threats: 1, altitude: 10, smoothness: 1, climb-energy: 2}
