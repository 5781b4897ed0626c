# The faithful SPSO (spso's defaults: the public code's asynchronous update, death penalty and
# uniform random paths) on the public code's own model, 100 runs: its final costs must follow the
# distribution of the public code in ../shared/data/reference/README.md (median 4717.9, mean
# 4845.8, about 28 % of runs on the eastern route above 5000).
#   starling run configs/experiments/faithful-spso.yaml --out results/faithful-spso
#   /usr/bin/python3 tools/compare-with-public-spso.py results/faithful-spso
name: faithful-spso
description: spso on christmas-ref, 500 x 200, 100 runs
seed: 2021
runs: 100
termination: {iterations: 200}
trace_every: 10
problems:
  - {name: uav-path, label: christmas-ref, scenario: ../scenarios/christmas-ref.yaml}
algorithms:
  - {name: spso, population: 500}
