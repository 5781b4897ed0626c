# The same scenario with and without the plugin's term, SPSO against PSO.
#   starling --plugin build/libclimb_energy.so run experiment.yaml
seed: 5
runs: 3
termination: {iterations: 60}
problems:
  - {name: uav-path, label: hilly-climb, scenario: hilly.yaml}
algorithms:
  - {name: spso, population: 60}
  - {name: pso, population: 60}
