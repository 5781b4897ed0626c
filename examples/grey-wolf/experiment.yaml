# The Grey Wolf Optimizer from this plugin next to SPSO and PSO.
seed: 11
runs: 4
termination: {evaluations: 10000}
problems:
  - {name: sphere, dimension: 10}
algorithms:
  - {name: gwo, population: 50}
  - {name: spso, population: 50}
  - {name: pso, population: 50}
