# A cost term that starling does not have, as an out-of-tree plugin: the energy of climbing,
# added to the UAV path cost of any safe-mode scenario that asks for it (docs/cost-model.md).
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/starling/prefix && cmake --build build
#   starling --plugin build/libclimb_energy.so plan hilly.yaml
cmake_minimum_required(VERSION 3.25)
project(starling_climb_energy LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(starling 0.1 REQUIRED)
# starling::path_planning: the UAV cost model whose terms this plugin adds to.
starling_add_plugin(NAME climb_energy SOURCES src/climb_energy.cpp
                    REGISTER climb_energy::register_components
                    LIBRARIES starling::path_planning)

enable_testing()
# The term shows in the plan's term table, with its value.
add_test(NAME climb_energy_in_a_plan
         COMMAND ${STARLING_EXECUTABLE} --plugin $<TARGET_FILE:climb_energy>
                 plan ${CMAKE_CURRENT_SOURCE_DIR}/hilly.yaml --set iterations=30
                 --set population=40)
set_tests_properties(climb_energy_in_a_plan PROPERTIES
                     PASS_REGULAR_EXPRESSION "climb-energy +[0-9]+\\.[0-9]+")
add_test(NAME climb_energy_in_an_experiment
         COMMAND ${STARLING_EXECUTABLE} --plugin $<TARGET_FILE:climb_energy>
                 run ${CMAKE_CURRENT_SOURCE_DIR}/experiment.yaml --threads 2
                 --out ${CMAKE_CURRENT_BINARY_DIR}/results-test)
set_tests_properties(climb_energy_in_an_experiment PROPERTIES PASS_REGULAR_EXPRESSION "hilly-climb")
