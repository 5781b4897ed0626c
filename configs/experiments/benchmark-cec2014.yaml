# The CEC 2014 suite (Liang, Qu and Suganthan 2013) through the pagmo bridge
# (plugins/pagmo): cec2014-f1 .. f30 with pagmo's official shift and rotation data, f* = 100 x
# the function's number. As the CEC protocol: D = 10 and 30, a budget of 10000 x D evaluations,
# 51 runs, the error f(x) - f* with errors below 1e-8 counted as 0. The algorithms and their
# settings are those of benchmark-functions.yaml (the PSO family with constriction coefficients).
#   starling run configs/experiments/benchmark-cec2014.yaml --out results/benchmark-cec2014
#   starling stats results/benchmark-cec2014
# About 5e9 evaluations: roughly an hour on 2 cores for D = 10 and 30 together (D = 10 alone:
# about 15 minutes; see docs/experiments.md).
name: benchmark-cec2014
description: CEC 2014 f1-f30 through pagmo, D = 10 and 30, 10000 x D evaluations, 51 runs
seed: 2014
runs: 51
trace_every: 10
# Never used (each problem sets its budget), but an experiment needs one.
termination: {evaluations: 100000}
statistics: {reference: spso-chain, metric: error, zero_below: 1e-8}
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
  # D = 30: 300000 evaluations
  - {name: cec2014-f1, label: cec2014-f1-30, dimension: 30, termination: &d30 {evaluations: 300000}}
  - {name: cec2014-f2, label: cec2014-f2-30, dimension: 30, termination: *d30}
  - {name: cec2014-f3, label: cec2014-f3-30, dimension: 30, termination: *d30}
  - {name: cec2014-f4, label: cec2014-f4-30, dimension: 30, termination: *d30}
  - {name: cec2014-f5, label: cec2014-f5-30, dimension: 30, termination: *d30}
  - {name: cec2014-f6, label: cec2014-f6-30, dimension: 30, termination: *d30}
  - {name: cec2014-f7, label: cec2014-f7-30, dimension: 30, termination: *d30}
  - {name: cec2014-f8, label: cec2014-f8-30, dimension: 30, termination: *d30}
  - {name: cec2014-f9, label: cec2014-f9-30, dimension: 30, termination: *d30}
  - {name: cec2014-f10, label: cec2014-f10-30, dimension: 30, termination: *d30}
  - {name: cec2014-f11, label: cec2014-f11-30, dimension: 30, termination: *d30}
  - {name: cec2014-f12, label: cec2014-f12-30, dimension: 30, termination: *d30}
  - {name: cec2014-f13, label: cec2014-f13-30, dimension: 30, termination: *d30}
  - {name: cec2014-f14, label: cec2014-f14-30, dimension: 30, termination: *d30}
  - {name: cec2014-f15, label: cec2014-f15-30, dimension: 30, termination: *d30}
  - {name: cec2014-f16, label: cec2014-f16-30, dimension: 30, termination: *d30}
  - {name: cec2014-f17, label: cec2014-f17-30, dimension: 30, termination: *d30}
  - {name: cec2014-f18, label: cec2014-f18-30, dimension: 30, termination: *d30}
  - {name: cec2014-f19, label: cec2014-f19-30, dimension: 30, termination: *d30}
  - {name: cec2014-f20, label: cec2014-f20-30, dimension: 30, termination: *d30}
  - {name: cec2014-f21, label: cec2014-f21-30, dimension: 30, termination: *d30}
  - {name: cec2014-f22, label: cec2014-f22-30, dimension: 30, termination: *d30}
  - {name: cec2014-f23, label: cec2014-f23-30, dimension: 30, termination: *d30}
  - {name: cec2014-f24, label: cec2014-f24-30, dimension: 30, termination: *d30}
  - {name: cec2014-f25, label: cec2014-f25-30, dimension: 30, termination: *d30}
  - {name: cec2014-f26, label: cec2014-f26-30, dimension: 30, termination: *d30}
  - {name: cec2014-f27, label: cec2014-f27-30, dimension: 30, termination: *d30}
  - {name: cec2014-f28, label: cec2014-f28-30, dimension: 30, termination: *d30}
  - {name: cec2014-f29, label: cec2014-f29-30, dimension: 30, termination: *d30}
  - {name: cec2014-f30, label: cec2014-f30-30, dimension: 30, termination: *d30}
algorithms:
  - {name: spso, label: spso-chain, population: 50, encoding: spherical-chain, w: 0.7298, w_damping: 1.0, c1: 1.49618, c2: 1.49618}
  - {name: spso, label: spso-hyper, population: 50, encoding: hyperspherical, w: 0.7298, w_damping: 1.0, c1: 1.49618, c2: 1.49618}
  - {name: pso, population: 50, w: 0.7298, w_damping: 1.0, c1: 1.49618, c2: 1.49618}
  - {name: theta-pso, population: 50, w: 0.7298, w_damping: 1.0, c1: 1.49618, c2: 1.49618}
  - {name: qpso, population: 50}
  - {name: de, population: 100}
  - {name: cmaes, restarts: ipop}
  - {name: lshade}
