name: flat-geo
mode: safe
units: metre
terrain: {type: flat, height: 12, width: 3000, depth: 2000, resolution: 10, origin: {latitude: 45.0, longitude: 7.0}}
start: {latitude: 45.001, longitude: 7.001, height: 120}
goal: {latitude: 45.015, longitude: 7.03, height: 120}
nodes: 5
altitude: {min: 100, max: 200}
threats: [{latitude: 45.008, longitude: 7.015, radius: 100, height: 50}, {x: 100, y: 100, radius: 20}]
cost: {weights: [1, 2, 3, 4], drone_size: 1, danger_distance: 5, ground_clearance: 3}
