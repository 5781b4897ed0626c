# Issue 12's bar for the scenario series: every algorithm of the paper's tables 1 and 3 finds a
# feasible path in at least 9 of 10 runs at n = 12 and 8 of 10 at n = 22 on christmas-1 ... 8, at
# the paper's budgets (docs/scenarios.md gives the measured counts).
#   starling run configs/experiments/christmas-feasibility.yaml --out results/christmas-feasibility
#   starling stats results/christmas-feasibility    # the summary table's feasible column
name: christmas-feasibility
description: the seven algorithms of tables 1 and 3 on christmas-1 ... 8 at n = 12 and 22; 10 runs
seed: 2021
runs: 10
termination: {iterations: 200}
trace_every: 20
problems:
  - {name: uav-path, label: christmas-1, scenario: ../scenarios/christmas-1.yaml, nodes: 12}
  - {name: uav-path, label: christmas-2, scenario: ../scenarios/christmas-2.yaml, nodes: 12}
  - {name: uav-path, label: christmas-3, scenario: ../scenarios/christmas-3.yaml, nodes: 12}
  - {name: uav-path, label: christmas-4, scenario: ../scenarios/christmas-4.yaml, nodes: 12}
  - {name: uav-path, label: christmas-5, scenario: ../scenarios/christmas-5.yaml, nodes: 12}
  - {name: uav-path, label: christmas-6, scenario: ../scenarios/christmas-6.yaml, nodes: 12}
  - {name: uav-path, label: christmas-7, scenario: ../scenarios/christmas-7.yaml, nodes: 12}
  - {name: uav-path, label: christmas-8, scenario: ../scenarios/christmas-8.yaml, nodes: 12}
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
  - {name: pso, population: 500}
  - {name: theta-pso, population: 500}
  - {name: qpso, population: 500}
  - {name: ga, population: 500, operators: "path-add-node,path-delete-node,path-merge-nodes"}
  - {name: de, population: 100, termination: {iterations: 1000}}
  - {name: abc, population: 250}
statistics: {reference: spso, alpha: 0.05}
