# The paper's weights as a list, on synthetic terrain.
mode: safe
terrain: {type: synthetic, seed: 2, width: 1000, depth: 1000, resolution: 10, relief: 100}
start: [100, 100, 150]
goal: [900, 900, 150]
nodes: 4
altitude: {min: 100, max: 200}
threats: [{x: 500, y: 500, radius: 80, height: 40}]
cost: {weights: [5, 1, 10, 1], turn_threshold: 10}
