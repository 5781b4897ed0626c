# Table 3 of Phung & Ha 2021 (Applied Soft Computing 107, 107376): SPSO against GA, DE and
# ABC with 10 line segments (n = 12). Eight scenarios on Christmas Island, 10 runs each, the
# paired t-test against SPSO at alpha = 0.05 (D+ / D- / N / NA). SPSO, GA and ABC make 500
# evaluations per iteration for 200 iterations; DE runs 100 x 1000 (section 5.3: the same
# number of evaluations, about 10^5).
#   starling run configs/experiments/paper-table3-safe.yaml --out results/paper-table3-safe
#   starling stats results/paper-table3-safe --table paper --decimals 0
# tools/reproduce-paper.sh runs tables 1-3; docs/reproduction.md compares with the paper.
# spso is the public code's SPSO (asynchronous update, death penalty, uniform random paths); the
# competitors use their documented defaults for paths (Deb's feasibility rules, waypoints started
# near the straight start-goal line; docs/algorithms.md), the choices the paper leaves open.
# This is the safe-mode version of paper-table3.yaml: the same scenarios costed in metres with
# the safe mode's flight checks (docs/cost-model.md).
name: paper-table3-safe
description: safe mode (metres); SPSO, GA, DE, ABC; n = 12; DE 100 x 1000, the others 500 x 200; 10 runs
seed: 2021
runs: 10
termination: {iterations: 200}
trace_every: 1
problems:
  - {name: uav-path, label: christmas-1, scenario: ../scenarios/christmas-1.yaml, mode: safe, nodes: 12}
  - {name: uav-path, label: christmas-2, scenario: ../scenarios/christmas-2.yaml, mode: safe, nodes: 12}
  - {name: uav-path, label: christmas-3, scenario: ../scenarios/christmas-3.yaml, mode: safe, nodes: 12}
  - {name: uav-path, label: christmas-4, scenario: ../scenarios/christmas-4.yaml, mode: safe, nodes: 12}
  - {name: uav-path, label: christmas-5, scenario: ../scenarios/christmas-5.yaml, mode: safe, nodes: 12}
  - {name: uav-path, label: christmas-6, scenario: ../scenarios/christmas-6.yaml, mode: safe, nodes: 12}
  - {name: uav-path, label: christmas-7, scenario: ../scenarios/christmas-7.yaml, mode: safe, nodes: 12}
  - {name: uav-path, label: christmas-8, scenario: ../scenarios/christmas-8.yaml, mode: safe, nodes: 12}
algorithms:
  - {name: spso, population: 500}
  # Roberge et al. 2013: the path operators add a node, delete a node, merge two nodes.
  - {name: ga, population: 500, operators: "path-add-node,path-delete-node,path-merge-nodes"}
  # Standard DE (Storn & Price 1997) on a smaller population for longer.
  - {name: de, population: 100, termination: {iterations: 1000}}
  # Standard ABC (Karaboga & Basturk 2008): 250 food sources, 250 employed and 250 onlooker
  # bees, so 500 evaluations per iteration like the swarms.
  - {name: abc, population: 250}
statistics: {reference: spso, alpha: 0.05}
