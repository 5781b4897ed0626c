# Beyond the paper (issue 17): spso-plus (an SPSO with a linear inertia schedule, and sub-swarms,
# restarts, opposition, topologies and a local search as switches; docs/algorithms.md) against
# the faithful spso, at the paper's budget of 100,500 evaluations per run (500 particles: 500 to
# start + 200 x 500), the same spherical-chain encoding and the same run settings (death penalty,
# uniform random paths).
# This file: the second target (beyond-the-paper.yaml has the first, christmas-ref);
#   christmas-1..8 at n = 12 and n = 22, 10 runs: significantly better than spso (Wilcoxon,
#   alpha 0.05) in >= 6 of the 16 cells and worse in none.
#   starling run configs/experiments/beyond-the-paper-scenarios.yaml --out results/beyond-scenarios
#   starling stats results/beyond-scenarios
# The measured results (which targets are met and which are not) are in docs/reproduction.md,
# "Beyond the paper". The benchmark-function target: beyond-the-paper-functions.yaml.
name: beyond-the-paper-scenarios
description: spso-plus against spso; christmas-1..8 at n = 12 and n = 22; 10 runs
seed: 2021
runs: 10
termination: {evaluations: 100500}
problems:
  - {name: uav-path, label: christmas-1-n12, scenario: ../scenarios/christmas-1.yaml, nodes: 12}
  - {name: uav-path, label: christmas-2-n12, scenario: ../scenarios/christmas-2.yaml, nodes: 12}
  - {name: uav-path, label: christmas-3-n12, scenario: ../scenarios/christmas-3.yaml, nodes: 12}
  - {name: uav-path, label: christmas-4-n12, scenario: ../scenarios/christmas-4.yaml, nodes: 12}
  - {name: uav-path, label: christmas-5-n12, scenario: ../scenarios/christmas-5.yaml, nodes: 12}
  - {name: uav-path, label: christmas-6-n12, scenario: ../scenarios/christmas-6.yaml, nodes: 12}
  - {name: uav-path, label: christmas-7-n12, scenario: ../scenarios/christmas-7.yaml, nodes: 12}
  - {name: uav-path, label: christmas-8-n12, scenario: ../scenarios/christmas-8.yaml, nodes: 12}
  - {name: uav-path, label: christmas-1-n22, scenario: ../scenarios/christmas-1.yaml, nodes: 22}
  - {name: uav-path, label: christmas-2-n22, scenario: ../scenarios/christmas-2.yaml, nodes: 22}
  - {name: uav-path, label: christmas-3-n22, scenario: ../scenarios/christmas-3.yaml, nodes: 22}
  - {name: uav-path, label: christmas-4-n22, scenario: ../scenarios/christmas-4.yaml, nodes: 22}
  - {name: uav-path, label: christmas-5-n22, scenario: ../scenarios/christmas-5.yaml, nodes: 22}
  - {name: uav-path, label: christmas-6-n22, scenario: ../scenarios/christmas-6.yaml, nodes: 22}
  - {name: uav-path, label: christmas-7-n22, scenario: ../scenarios/christmas-7.yaml, nodes: 22}
  - {name: uav-path, label: christmas-8-n22, scenario: ../scenarios/christmas-8.yaml, nodes: 22}
algorithms:
  - {name: spso, population: 500}
  - {name: spso-plus, population: 500}
statistics: {reference: spso, alpha: 0.05}
