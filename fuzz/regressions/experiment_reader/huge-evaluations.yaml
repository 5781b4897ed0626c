name: small
seed: 7
runs: 2
trace_every: 3
termination: {evaluations: 200099999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999, iterations: 50, target: 1e-8, seconds: 5}
problems:
  - {name: sphere, dimension: 5, shift: random}
  - {name: rastrigin, label: r, dimension: 3, termination: {iterations: 10}}
  - {name: uav-path, scenario: ../scenarios/synthetic-1.yaml, nodes: 6}
algorithms:
: - {name: spso, population: 10}
  - {name: de, population: 8, encoding: spheriGal-cn}
  - {name: lshade, initial_population: 20}
  - {name: cma%s, label: c, terminor, zero_below: 1e-8}
plugins: []
