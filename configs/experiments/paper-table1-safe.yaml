# Table 1 of Phung & Ha 2021 (Applied Soft Computing 107, 107376): the PSO variants with
# 10 line segments (n = 12). Eight scenarios on Christmas Island, 10 runs each, the paired
# t-test against SPSO at alpha = 0.05 (D+ / D- / N / NA). The paper's parameters: 500
# particles x 200 iterations, w = 1 damped by 0.98 per iteration, c1 = c2 = 1.5 (the pso
# defaults).
#   starling run configs/experiments/paper-table1-safe.yaml --out results/paper-table1-safe
#   starling stats results/paper-table1-safe --table paper --decimals 0
# tools/reproduce-paper.sh runs tables 1-3; docs/reproduction.md compares with the paper.
# spso is the public code's SPSO (asynchronous update, death penalty, uniform random paths); the
# competitors use their documented defaults for paths (Deb's feasibility rules, waypoints started
# near the straight start-goal line; docs/algorithms.md), the choices the paper leaves open.
# This is the safe-mode version of paper-table1.yaml: the same scenarios costed in metres with
# the safe mode's flight checks (docs/cost-model.md).
name: paper-table1-safe
description: safe mode (metres); SPSO, PSO, theta-PSO, QPSO; n = 12; 500 x 200; 10 runs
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
  - {name: pso, population: 500}
  - {name: theta-pso, population: 500}
  - {name: qpso, population: 500}
statistics: {reference: spso, alpha: 0.05}
