# Optimizer tests: convergence, the Run contract (bounds, budgets, terminations, seeds),
# infinite costs, GA operators, schedules and registrations. The contract tests run over every
# algorithm the registry holds (support/contract_checks.hpp): adding an algorithm adds nothing
# here.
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
    test_throw_away_algorithm.cpp
    support/contract_checks.cpp
  LIBRARIES starling::algorithms)
# The schedule test reads the internal run-length helper.
target_include_directories(algorithms_tests PRIVATE ${PROJECT_SOURCE_DIR}/algorithms/src)

# The same tests again with a plugin's algorithm in the registry: the Grey Wolf example
# (examples/grey-wolf) built here as a plugin and loaded through STARLING_PLUGIN_PATH
# (support/algorithm_testing.hpp). STARLING_CONTRACT_EXPECTS makes the run fail if it is missing.
set(contract_plugin_dir ${CMAKE_CURRENT_BINARY_DIR}/contract-plugins)
starling_add_plugin(NAME contract_grey_wolf
                    SOURCES ${PROJECT_SOURCE_DIR}/examples/grey-wolf/src/grey_wolf.cpp
                    REGISTER grey_wolf::register_components OUTPUT_DIRECTORY ${contract_plugin_dir})
add_dependencies(algorithms_tests contract_grey_wolf)
add_test(NAME "algorithms_tests: the whole contract over a plugin's algorithm (gwo)"
         COMMAND algorithms_tests)
set_tests_properties("algorithms_tests: the whole contract over a plugin's algorithm (gwo)"
                     PROPERTIES ENVIRONMENT
                     "STARLING_PLUGIN_PATH=${contract_plugin_dir};STARLING_CONTRACT_EXPECTS=gwo;STARLING_SHARED_DIR=${STARLING_SHARED_DIR}")
