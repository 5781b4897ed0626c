# Optimizer tests: convergence, the Run contract (bounds, budgets, terminations, seeds),
# infinite costs, GA operators, schedules and registrations.
starling_add_test(NAME algorithms_tests
  SOURCES
    test_convergence.cpp
    test_run_contract.cpp
    test_infinite_costs.cpp
    test_constraint_rules.cpp
    test_ga_operators.cpp
    test_schedules.cpp
    test_registration.cpp
    test_spso_plus.cpp
  LIBRARIES starling::algorithms)
# The schedule test reads the internal run-length helper.
target_include_directories(algorithms_tests PRIVATE ${PROJECT_SOURCE_DIR}/algorithms/src)
