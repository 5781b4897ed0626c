# Beyond the paper (issue 17): spso-plus (an SPSO with a linear inertia schedule, and sub-swarms,
# restarts, opposition, topologies and a local search as switches; docs/algorithms.md) against
# the faithful spso, at the paper's budget of 100,500 evaluations per run (500 particles: 500 to
# start + 200 x 500), the same spherical-chain encoding and the same run settings (death penalty,
# uniform random paths).
#   christmas-ref, 100 runs: the target is mean <= 4707 and no run above 5000 (the eastern route);
#   christmas-1..8 at n = 12 and n = 22, 10 runs: beyond-the-paper-scenarios.yaml.
#   starling run configs/experiments/beyond-the-paper.yaml --out results/beyond-the-paper
#   starling stats results/beyond-the-paper
# The measured results (which targets are met and which are not) are in docs/reproduction.md,
# "Beyond the paper". The benchmark-function target: beyond-the-paper-functions.yaml.
name: beyond-the-paper
description: spso-plus against spso on christmas-ref, 100,500 evaluations, 100 runs
seed: 2021
runs: 100
termination: {evaluations: 100500}
problems:
  - {name: uav-path, label: christmas-ref, scenario: ../scenarios/christmas-ref.yaml}
algorithms:
  - {name: spso, population: 500}
  - {name: spso-plus, population: 500}
statistics: {reference: spso, alpha: 0.05}
