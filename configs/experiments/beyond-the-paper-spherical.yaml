# Beyond the paper (issue 17, item 3): SPSO's spherical encodings on functions. The free
# spherical chain and the hyperspherical vector, old (the defaults: one chain through every
# point, one vector, an azimuth interval of two turns, steps clamped at the box) against new:
#   spherical-chain: chain_length 1 (every 3-d or 2-d point one spherical step from the centre
#     of the box), azimuth periodic (one turn, wrapped round by the optimizer), length
#     to-box-edge (r the fraction of the way to the box's edge: nothing clamped);
#   hyperspherical: block_size 2 (polar pairs: no poles), azimuth periodic, length to-box-edge;
# on the shifted sphere and the shifted ellipsoid (condition 1e6), unrotated and rotated, D = 10
# and 30, 10000 x D evaluations, 10 runs, errors below 1e-8 counted as 0 (the CEC protocol).
# Cartesian pso and spso-plus show what a PSO reaches in the same cell without a spherical map.
# spso is the paper's loop; it and spso-plus wrap the periodic coordinates round; spso-plus runs as in beyond-the-paper-functions.yaml (one
# swarm, w from 0.9 to 0.2, constant c1 = c2 = 1.49618, its final (1+1)-CMA-ES polish).
# The last four rows polish in the problem's coordinates (polish_space: decision) while the swarm
# keeps the spherical encoding. About 5 min of one core:
#   starling run configs/experiments/beyond-the-paper-spherical.yaml --threads 1 --out results/beyond-spherical
#   starling stats results/beyond-spherical --table summary
# and the runs at error < 1e-8 of each cell from runs.jsonl: docs/reproduction.md, "Beyond the
# paper", item 3.
name: beyond-the-paper-spherical
description: spherical chain and hyperspherical encodings, old and new, on shifted (rotated) sphere and ellipsoid, D = 10, 30
seed: 2014
runs: 10
trace_every: 10
termination: {evaluations: 100000}
statistics: {reference: spso-chain, metric: error, zero_below: 1e-8}
problems:
  # D = 10: 100000 evaluations
  - {name: sphere, label: sphere-10, dimension: 10, shift: random, shift_seed: 1, termination: &d10 {evaluations: 100000}}
  - {name: ellipsoid, label: ellipsoid-10, dimension: 10, shift: random, shift_seed: 2, termination: *d10}
  - {name: ellipsoid, label: rotated-ellipsoid-10, dimension: 10, shift: random, shift_seed: 2, rotation: random, rotation_seed: 2, termination: *d10}
  # D = 30: 300000 evaluations
  - {name: sphere, label: sphere-30, dimension: 30, shift: random, shift_seed: 1, termination: &d30 {evaluations: 300000}}
  - {name: ellipsoid, label: ellipsoid-30, dimension: 30, shift: random, shift_seed: 2, termination: *d30}
  - {name: ellipsoid, label: rotated-ellipsoid-30, dimension: 30, shift: random, shift_seed: 2, rotation: random, rotation_seed: 2, termination: *d30}
algorithms:
  # The encodings' defaults (as in benchmark-functions.yaml)
  - {name: spso, label: spso-chain, population: 50, encoding: spherical-chain, w: 0.7298, w_damping: 1.0, c1: 1.49618, c2: 1.49618}
  - {name: spso, label: spso-hyper, population: 50, encoding: hyperspherical, w: 0.7298, w_damping: 1.0, c1: 1.49618, c2: 1.49618}
  - {name: spso-plus, label: spso-plus-chain, population: 50, encoding: spherical-chain, swarms: 1, w: 0.9, w_end: 0.2, acceleration: constant, c1: 1.49618, c2: 1.49618}
  - {name: spso-plus, label: spso-plus-hyper, population: 50, encoding: hyperspherical, swarms: 1, w: 0.9, w_end: 0.2, acceleration: constant, c1: 1.49618, c2: 1.49618}
  # New, in spso: decoupled (chain_length 1; block_size 2: polar pairs) and length to-box-edge.
  # With the azimuth of two turns (clamped), as spso ran before it read periodic_coordinates():
  - {name: spso, label: spso-chain-new, population: 50, encoding: {name: spherical-chain, chain_length: 1, length: to-box-edge}, w: 0.7298, w_damping: 1.0, c1: 1.49618, c2: 1.49618}
  - {name: spso, label: spso-hyper-new, population: 50, encoding: {name: hyperspherical, block_size: 2, length: to-box-edge}, w: 0.7298, w_damping: 1.0, c1: 1.49618, c2: 1.49618}
  # And with the periodic azimuth, which spso (pso.cpp) now wraps round too:
  - {name: spso, label: spso-chain-periodic, population: 50, encoding: {name: spherical-chain, chain_length: 1, azimuth: periodic, length: to-box-edge}, w: 0.7298, w_damping: 1.0, c1: 1.49618, c2: 1.49618}
  - {name: spso, label: spso-hyper-periodic, population: 50, encoding: {name: hyperspherical, block_size: 2, azimuth: periodic, length: to-box-edge}, w: 0.7298, w_damping: 1.0, c1: 1.49618, c2: 1.49618}
  # New, in spso-plus: the same and a periodic azimuth, which spso-plus wraps round.
  - {name: spso-plus, label: spso-plus-chain-new, population: 50, encoding: {name: spherical-chain, chain_length: 1, azimuth: periodic, length: to-box-edge}, swarms: 1, w: 0.9, w_end: 0.2, acceleration: constant, c1: 1.49618, c2: 1.49618}
  - {name: spso-plus, label: spso-plus-hyper-new, population: 50, encoding: {name: hyperspherical, block_size: 2, azimuth: periodic, length: to-box-edge}, swarms: 1, w: 0.9, w_end: 0.2, acceleration: constant, c1: 1.49618, c2: 1.49618}
  # Ablation of the new chain in spso-plus: each of its two other options off in turn
  - {name: spso-plus, label: spso-plus-chain-new-interval, population: 50, encoding: {name: spherical-chain, chain_length: 1, length: to-box-edge}, swarms: 1, w: 0.9, w_end: 0.2, acceleration: constant, c1: 1.49618, c2: 1.49618}
  - {name: spso-plus, label: spso-plus-chain-new-absolute, population: 50, encoding: {name: spherical-chain, chain_length: 1, azimuth: periodic}, swarms: 1, w: 0.9, w_end: 0.2, acceleration: constant, c1: 1.49618, c2: 1.49618}
  # No spherical map: what a PSO reaches in the same cell
  - {name: pso, population: 50, w: 0.7298, w_damping: 1.0, c1: 1.49618, c2: 1.49618}
  - {name: spso-plus, label: spso-plus-cartesian, population: 50, encoding: cartesian, swarms: 1, w: 0.9, w_end: 0.2, acceleration: constant, c1: 1.49618, c2: 1.49618}
  # The rotated ellipsoids: the same with 30 % of the run for the CMA-ES polish instead of 5 %
  - {name: spso-plus, label: spso-plus-chain-new-polish30, population: 50, encoding: {name: spherical-chain, chain_length: 1, azimuth: periodic, length: to-box-edge}, swarms: 1, w: 0.9, w_end: 0.2, acceleration: constant, c1: 1.49618, c2: 1.49618, polish: 0.3}
  - {name: spso-plus, label: spso-plus-hyper-new-polish30, population: 50, encoding: {name: hyperspherical, block_size: 2, azimuth: periodic, length: to-box-edge}, swarms: 1, w: 0.9, w_end: 0.2, acceleration: constant, c1: 1.49618, c2: 1.49618, polish: 0.3}
  - {name: spso-plus, label: spso-plus-cartesian-polish30, population: 50, encoding: cartesian, swarms: 1, w: 0.9, w_end: 0.2, acceleration: constant, c1: 1.49618, c2: 1.49618, polish: 0.3}
  # The hybrid: the swarm in spherical coordinates, the polish in the problem's (polish_space:
  # decision: the global best decoded, each candidate encoded back), with 5 % and 30 % of the run
  - {name: spso-plus, label: spso-plus-chain-new-decision, population: 50, encoding: {name: spherical-chain, chain_length: 1, azimuth: periodic, length: to-box-edge}, swarms: 1, w: 0.9, w_end: 0.2, acceleration: constant, c1: 1.49618, c2: 1.49618, polish_space: decision}
  - {name: spso-plus, label: spso-plus-hyper-new-decision, population: 50, encoding: {name: hyperspherical, block_size: 2, azimuth: periodic, length: to-box-edge}, swarms: 1, w: 0.9, w_end: 0.2, acceleration: constant, c1: 1.49618, c2: 1.49618, polish_space: decision}
  - {name: spso-plus, label: spso-plus-chain-new-decision-polish30, population: 50, encoding: {name: spherical-chain, chain_length: 1, azimuth: periodic, length: to-box-edge}, swarms: 1, w: 0.9, w_end: 0.2, acceleration: constant, c1: 1.49618, c2: 1.49618, polish: 0.3, polish_space: decision}
  - {name: spso-plus, label: spso-plus-hyper-new-decision-polish30, population: 50, encoding: {name: hyperspherical, block_size: 2, azimuth: periodic, length: to-box-edge}, swarms: 1, w: 0.9, w_end: 0.2, acceleration: constant, c1: 1.49618, c2: 1.49618, polish: 0.3, polish_space: decision}
