# The pagmo bridge: pagmo algorithms as starling optimizers, starling problems as pagmo UDPs,
# pagmo's CEC suites as starling problems. Sizes are small: the whole file runs in seconds, also
# under the sanitizers.
starling_add_test(NAME pagmo_tests
  SOURCES problem_adapter_test.cpp optimizer_test.cpp infeasible_test.cpp cec_problem_test.cpp
  LIBRARIES starling::pagmo starling::algorithms starling::framework)
