# Ablation of spso-plus (docs/algorithms.md, "spso-plus"): each of its default mechanisms
# switched off in turn, and all of them, next to the faithful spso, on christmas-ref and two of
# the hard rebuilt scenarios (christmas-3 and christmas-7, n = 12). 30 runs each, the paper's
# budget of 100,500 evaluations, Wilcoxon against spso-plus.
#   starling run configs/experiments/beyond-the-paper-ablation.yaml --out results/beyond-ablation
#   starling stats results/beyond-ablation
# Rows: the defaults; each default mechanism off in turn (the 5 sub-swarms, the time-varying
# acceleration, the shrinking swarm, the polish, the linear inertia schedule) and all of them
# (the paper's PSO loop); the faithful spso; the defaults of the previous version (2 sub-swarms
# merged at 70 %, w to 0.1, c1 = c2 = 1.5, nothing else); then mechanisms that are off by
# default switched on (8 sub-swarms, opposition, restarts, local search, von Neumann topology in
# one swarm).
name: beyond-the-paper-ablation
description: spso-plus with each mechanism switched in turn; christmas-ref, christmas-3, christmas-7
seed: 2021
runs: 30
termination: {evaluations: 100500}
problems:
  - {name: uav-path, label: christmas-ref, scenario: ../scenarios/christmas-ref.yaml}
  - {name: uav-path, label: christmas-3-n12, scenario: ../scenarios/christmas-3.yaml, nodes: 12}
  - {name: uav-path, label: christmas-7-n12, scenario: ../scenarios/christmas-7.yaml, nodes: 12}
algorithms:
  - {name: spso-plus, population: 500}
  - {name: spso-plus, label: no-swarms, population: 500, swarms: 1}
  - {name: spso-plus, label: constant-acceleration, population: 500, acceleration: constant, c1: 1.5, c2: 1.5}
  - {name: spso-plus, label: no-shrinking, population: 500, population_end: 0}
  - {name: spso-plus, label: no-polish, population: 500, polish: 0}
  - {name: spso-plus, label: damped-inertia, population: 500, inertia: damped}
  - {name: spso-plus, label: all-off, population: 500, swarms: 1, acceleration: constant, c1: 1.5, c2: 1.5, population_end: 0, polish: 0, inertia: damped}
  - {name: spso, population: 500}
  - {name: spso-plus, label: previous-defaults, population: 500, swarms: 2, merge_at: 0.7, w_end: 0.1, acceleration: constant, c1: 1.5, c2: 1.5, population_end: 0, polish: 0}
  - {name: spso-plus, label: plus-swarms-8, population: 500, swarms: 8, merge_at: 0.7}
  - {name: spso-plus, label: plus-opposition, population: 500, opposition: true}
  - {name: spso-plus, label: plus-restarts, population: 500, restart_after: 10, restart_tolerance: 1e-4, restart_keeps_best: false}
  - {name: spso-plus, label: plus-local-search, population: 500, local_search_every: 10, local_search_evaluations: 100}
  - {name: spso-plus, label: plus-von-neumann, population: 500, swarms: 1, topology: von-neumann}
statistics: {reference: spso-plus, alpha: 0.05}
