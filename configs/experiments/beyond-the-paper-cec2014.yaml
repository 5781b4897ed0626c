# Beyond the paper (issue 17, item 3): the new spherical encodings on CEC 2014 at D = 10, through
# the pagmo bridge, in the protocol of benchmark-cec2014.yaml (10000 x D evaluations, 51 runs,
# errors below 1e-8 counted as 0). Only the two new SPSO columns: spso-plus with the decoupled,
# periodic, to-box-edge spherical chain and hyperspherical pairs, as in
# beyond-the-paper-spherical.yaml. The other columns of the Friedman table in docs/experiments.md
# are benchmark-cec2014.yaml's (same seed, same problem labels). About 27 min of one core:
#   starling run configs/experiments/beyond-the-paper-cec2014.yaml --threads 1 --out results/beyond-cec2014
#   starling stats results/beyond-cec2014 --table summary
name: beyond-the-paper-cec2014
description: the new spherical encodings in spso-plus on CEC 2014 f1-f30 through pagmo, D = 10, 51 runs
seed: 2014
runs: 51
trace_every: 10
# Never used (each problem sets its budget), but an experiment needs one.
termination: {evaluations: 100000}
statistics: {reference: spso-plus-chain-new, metric: error, zero_below: 1e-8}
problems:
  # D = 10: 100000 evaluations
  - {name: cec2014-f1, label: cec2014-f1-10, dimension: 10, termination: &d10 {evaluations: 100000}}
  - {name: cec2014-f2, label: cec2014-f2-10, dimension: 10, termination: *d10}
  - {name: cec2014-f3, label: cec2014-f3-10, dimension: 10, termination: *d10}
  - {name: cec2014-f4, label: cec2014-f4-10, dimension: 10, termination: *d10}
  - {name: cec2014-f5, label: cec2014-f5-10, dimension: 10, termination: *d10}
  - {name: cec2014-f6, label: cec2014-f6-10, dimension: 10, termination: *d10}
  - {name: cec2014-f7, label: cec2014-f7-10, dimension: 10, termination: *d10}
  - {name: cec2014-f8, label: cec2014-f8-10, dimension: 10, termination: *d10}
  - {name: cec2014-f9, label: cec2014-f9-10, dimension: 10, termination: *d10}
  - {name: cec2014-f10, label: cec2014-f10-10, dimension: 10, termination: *d10}
  - {name: cec2014-f11, label: cec2014-f11-10, dimension: 10, termination: *d10}
  - {name: cec2014-f12, label: cec2014-f12-10, dimension: 10, termination: *d10}
  - {name: cec2014-f13, label: cec2014-f13-10, dimension: 10, termination: *d10}
  - {name: cec2014-f14, label: cec2014-f14-10, dimension: 10, termination: *d10}
  - {name: cec2014-f15, label: cec2014-f15-10, dimension: 10, termination: *d10}
  - {name: cec2014-f16, label: cec2014-f16-10, dimension: 10, termination: *d10}
  - {name: cec2014-f17, label: cec2014-f17-10, dimension: 10, termination: *d10}
  - {name: cec2014-f18, label: cec2014-f18-10, dimension: 10, termination: *d10}
  - {name: cec2014-f19, label: cec2014-f19-10, dimension: 10, termination: *d10}
  - {name: cec2014-f20, label: cec2014-f20-10, dimension: 10, termination: *d10}
  - {name: cec2014-f21, label: cec2014-f21-10, dimension: 10, termination: *d10}
  - {name: cec2014-f22, label: cec2014-f22-10, dimension: 10, termination: *d10}
  - {name: cec2014-f23, label: cec2014-f23-10, dimension: 10, termination: *d10}
  - {name: cec2014-f24, label: cec2014-f24-10, dimension: 10, termination: *d10}
  - {name: cec2014-f25, label: cec2014-f25-10, dimension: 10, termination: *d10}
  - {name: cec2014-f26, label: cec2014-f26-10, dimension: 10, termination: *d10}
  - {name: cec2014-f27, label: cec2014-f27-10, dimension: 10, termination: *d10}
  - {name: cec2014-f28, label: cec2014-f28-10, dimension: 10, termination: *d10}
  - {name: cec2014-f29, label: cec2014-f29-10, dimension: 10, termination: *d10}
  - {name: cec2014-f30, label: cec2014-f30-10, dimension: 10, termination: *d10}
algorithms:
  - {name: spso-plus, label: spso-plus-chain-new, population: 50, encoding: {name: spherical-chain, chain_length: 1, azimuth: periodic, length: to-box-edge}, swarms: 1, w: 0.9, w_end: 0.2, acceleration: constant, c1: 1.49618, c2: 1.49618}
  - {name: spso-plus, label: spso-plus-hyper-new, population: 50, encoding: {name: hyperspherical, block_size: 2, azimuth: periodic, length: to-box-edge}, swarms: 1, w: 0.9, w_end: 0.2, acceleration: constant, c1: 1.49618, c2: 1.49618}
