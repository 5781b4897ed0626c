# A first experiment that finishes in seconds: SPSO against PSO on the built-in synthetic
# scenario (no DEM needed), 10 runs each on a small budget (100 particles x 100 iterations).
#   starling run configs/experiments/quick.yaml --out results/quick
#   starling stats results/quick
# docs/experiments.md describes every key.
name: quick
description: SPSO vs PSO on synthetic-1, small budget
seed: 1
runs: 10
termination: {iterations: 100}
problems:
  - name: uav-path
    label: synthetic-1
    scenario: ../scenarios/synthetic-1.yaml
    nodes: 12
algorithms:
  - {name: spso, population: 100}
  - {name: pso, population: 100}
statistics: {reference: spso}
