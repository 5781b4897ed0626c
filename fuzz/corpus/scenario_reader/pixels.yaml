mode: reference
units: pixel
terrain: {type: synthetic, seed: 3, width: 800, depth: 600, resolution: 20, base: 5, relief: 200}
start: [2, 2, 100]
goal: [38, 28, 100]
nodes: 7
threats: []
