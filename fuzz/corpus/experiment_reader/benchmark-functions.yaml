# The classic benchmark functions in the CEC protocol's terms: each function shifted (its
# optimum moved to a random point drawn from shift_seed), D = 10 and 30, a budget of
# 10000 x D evaluations, 51 runs, and the error f(x) - f* with errors below 1e-8 counted as 0.
# SPSO appears in both spherical encodings: the spherical chain (the paper's SPSO; with no
# start and goal the chain of 3-d points starts at the centre of the box, see
# framework/include/starling/core/encodings/spherical_chain.hpp) and one hyperspherical vector
# (r, theta_1..theta_{D-1}) about the box's centre.
#   starling run configs/experiments/benchmark-functions.yaml --out results/benchmark-functions
#   starling stats results/benchmark-functions        (metric error, zero below 1e-8: see below)
name: benchmark-functions
description: shifted classic functions, D = 10 and 30, 10000 x D evaluations, 51 runs
seed: 2014
runs: 51
# Thousands of iterations per run: keep every 10th of the trace (and the last).
trace_every: 10
# Never used (each problem sets its budget), but an experiment needs one.
termination: {evaluations: 100000}
statistics: {reference: spso-chain, metric: error, zero_below: 1e-8}
problems:
  # D = 10: 100000 evaluations
  - {name: sphere, label: sphere-10, dimension: 10, shift: random, shift_seed: 1, termination: &d10 {evaluations: 100000}}
  - {name: ellipsoid, label: ellipsoid-10, dimension: 10, shift: random, shift_seed: 2, termination: *d10}
  - {name: rosenbrock, label: rosenbrock-10, dimension: 10, shift: random, shift_seed: 3, termination: *d10}
  - {name: rastrigin, label: rastrigin-10, dimension: 10, shift: random, shift_seed: 4, termination: *d10}
  - {name: ackley, label: ackley-10, dimension: 10, shift: random, shift_seed: 5, termination: *d10}
  - {name: griewank, label: griewank-10, dimension: 10, shift: random, shift_seed: 6, termination: *d10}
  - {name: schwefel, label: schwefel-10, dimension: 10, shift: random, shift_seed: 7, termination: *d10}
  - {name: levy, label: levy-10, dimension: 10, shift: random, shift_seed: 8, termination: *d10}
  - {name: zakharov, label: zakharov-10, dimension: 10, shift: random, shift_seed: 9, termination: *d10}
  - {name: styblinski-tang, label: styblinski-tang-10, dimension: 10, shift: random, shift_seed: 10, termination: *d10}
  # D = 30: 300000 evaluations
  - {name: sphere, label: sphere-30, dimension: 30, shift: random, shift_seed: 1, termination: &d30 {evaluations: 300000}}
  - {name: ellipsoid, label: ellipsoid-30, dimension: 30, shift: random, shift_seed: 2, termination: *d30}
  - {name: rosenbrock, label: rosenbrock-30, dimension: 30, shift: random, shift_seed: 3, termination: *d30}
  - {name: rastrigin, label: rastrigin-30, dimension: 30, shift: random, shift_seed: 4, termination: *d30}
  - {name: ackley, label: ackley-30, dimension: 30, shift: random, shift_seed: 5, termination: *d30}
  - {name: griewank, label: griewank-30, dimension: 30, shift: random, shift_seed: 6, termination: *d30}
  - {name: schwefel, label: schwefel-30, dimension: 30, shift: random, shift_seed: 7, termination: *d30}
  - {name: levy, label: levy-30, dimension: 30, shift: random, shift_seed: 8, termination: *d30}
  - {name: zakharov, label: zakharov-30, dimension: 30, shift: random, shift_seed: 9, termination: *d30}
  - {name: styblinski-tang, label: styblinski-tang-30, dimension: 30, shift: random, shift_seed: 10, termination: *d30}
# The PSO family runs with Clerc and Kennedy's constriction coefficients (w = 0.7298 constant,
# c1 = c2 = 1.49618), the standard setting for budgets of thousands of iterations. The paper's
# w = 1 damped by 0.98 per iteration is tuned to its 200 iterations: w is below 0.02 after 200
# and about 1e-9 after 1000, so over a 2000-6000 iteration budget the swarm would stop moving
# after its first few hundred iterations.
algorithms:
  - {name: spso, label: spso-chain, population: 50, encoding: spherical-chain, w: 0.7298, w_damping: 1.0, c1: 1.49618, c2: 1.49618}
  - {name: spso, label: spso-hyper, population: 50, encoding: hyperspherical, w: 0.7298, w_damping: 1.0, c1: 1.49618, c2: 1.49618}
  - {name: pso, population: 50, w: 0.7298, w_damping: 1.0, c1: 1.49618, c2: 1.49618}
  - {name: theta-pso, population: 50, w: 0.7298, w_damping: 1.0, c1: 1.49618, c2: 1.49618}
  - {name: qpso, population: 50}
  - {name: de, population: 100}
  - {name: cmaes, restarts: ipop}
  - {name: lshade}
# The CEC 2014 suite through the pagmo bridge, in the same protocol: benchmark-cec2014.yaml.
