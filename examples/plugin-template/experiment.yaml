# Random search from this plugin against SPSO on a benchmark function.
seed: 1
runs: 3
termination: {evaluations: 5000}
problems:
  - {name: sphere, dimension: 6}
algorithms:
  - {name: random-search, population: 50}
  - {name: spso, population: 50}
