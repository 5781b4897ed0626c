name: small
seed: 7
runs: 2
trace_every: 3
termination: {evaluations: 2000, iterations: 50, target: 1e-8, seconds: 5}
problems:
  - {name: sphere, dimension: 5, shift: random}
  - {name: rastrigin, label: r, dimension: 3, termination: {iterations: 10}}
  - {name: uav-path, scenario: ../scenarios/synthetic-1.yaml, nodes: 6}
algorithms:
  - {name: spso, population: 10}
  - {name: de, {evaluations: 100}}
statistics: {referenceÿÿÿêso, alpha: 0.01, metric: error, zero_below: 1e-8}
plugins: []
