# The paper's seven algorithms on its scenario-1 model (christmas-ref, the public code's model in
# its own units), at the paper's budgets, 10 runs each: the check that every competitor reaches
# the paper's level (table 1 and 3, scenario 1). spso is the public code's (death penalty,
# uniform random paths); the others use their defaults for paths: Deb's feasibility rules and
# waypoints started near the straight start-goal line (docs/reproduction.md).
#   starling run configs/experiments/paper-competitors.yaml --out results/paper-competitors
#   starling stats results/paper-competitors --table paper --decimals 0
name: paper-competitors
description: SPSO, PSO, theta-PSO, QPSO, GA, DE, ABC on christmas-ref; paper budgets; 10 runs
seed: 2021
runs: 10
termination: {iterations: 200}
problems:
  - {name: uav-path, label: christmas-ref, scenario: ../scenarios/christmas-ref.yaml}
algorithms:
  - {name: spso, population: 500}
  - {name: pso, population: 500}
  - {name: theta-pso, population: 500}
  - {name: qpso, population: 500}
  - {name: ga, population: 500, operators: "path-add-node,path-delete-node,path-merge-nodes"}
  - {name: de, population: 100, termination: {iterations: 1000}}
  - {name: abc, population: 250}
statistics: {reference: spso, alpha: 0.05}
