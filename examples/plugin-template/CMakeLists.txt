# The smallest working starling plugin: one optimizer (random search), built out of tree against
# an installed starling:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/starling/prefix
#   cmake --build build && ctest --test-dir build
cmake_minimum_required(VERSION 3.25)
project(starling_plugin_template LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(starling 0.1 REQUIRED)

# Builds librandom_search.so with the entry point that registers our components.
starling_add_plugin(NAME random_search
                    SOURCES src/random_search.cpp
                    REGISTER template_plugin::register_components)

# The test: starling loads the plugin, lists the algorithm and runs a tiny experiment with it.
enable_testing()
add_test(NAME plugin_is_listed
         COMMAND ${STARLING_EXECUTABLE} --plugin $<TARGET_FILE:random_search> list algorithms)
set_tests_properties(plugin_is_listed PROPERTIES PASS_REGULAR_EXPRESSION "random-search")
add_test(NAME plugin_runs_in_an_experiment
         COMMAND ${STARLING_EXECUTABLE} --plugin $<TARGET_FILE:random_search>
                 run ${CMAKE_CURRENT_SOURCE_DIR}/experiment.yaml --threads 1
                 --out ${CMAKE_CURRENT_BINARY_DIR}/results-test)
set_tests_properties(plugin_runs_in_an_experiment PROPERTIES
                     PASS_REGULAR_EXPRESSION "random-search"
                     FIXTURES_SETUP results)
