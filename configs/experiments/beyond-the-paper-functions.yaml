# Beyond the paper (issue 17), third target: spso-plus is not significantly worse than the
# faithful SPSO on the classic benchmark functions (the protocol of benchmark-functions.yaml:
# shifted, D = 10 and 30, 10000 x D evaluations, errors below 1e-8 counted as 0, Wilcoxon at
# alpha 0.05), 10 runs (the CEC protocol has 51: raise `runs` for it; 10 keep the file at about
# three minutes of one core). Both in the spherical-chain encoding, 50 particles; spso with the
# constriction coefficients benchmark-functions.yaml gives it; spso-plus with the classic linear
# schedule for long budgets (w from 0.9 to 0.2, Shi & Eberhart 1998) and the same c1, c2, in one
# swarm. Its path defaults (w from 1.0 to 0.1, c1 = c2 = 1.5, 2 sub-swarms) were worse than spso
# on ackley-10 and zakharov-10 (docs/reproduction.md, "Beyond the paper").
#   starling run configs/experiments/beyond-the-paper-functions.yaml --out results/beyond-functions
#   starling stats results/beyond-functions
name: beyond-the-paper-functions
description: spso-plus against spso on shifted classic functions, D = 10 and 30, 10 runs
seed: 2014
runs: 10
trace_every: 10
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
algorithms:
  - {name: spso, label: spso-chain, population: 50, encoding: spherical-chain, w: 0.7298, w_damping: 1.0, c1: 1.49618, c2: 1.49618}
  - {name: spso-plus, label: spso-plus-chain, population: 50, encoding: spherical-chain, swarms: 1, w: 0.9, w_end: 0.2, acceleration: constant, c1: 1.49618, c2: 1.49618}
