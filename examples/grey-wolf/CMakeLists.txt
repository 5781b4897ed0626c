# An optimizer that starling does not have, as an out-of-tree plugin: the Grey Wolf Optimizer
# (Mirjalili, Mirjalili & Lewis, Advances in Engineering Software 69, 2014).
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/starling/prefix && cmake --build build
#   starling --plugin build/libgrey_wolf.so run experiment.yaml
cmake_minimum_required(VERSION 3.25)
project(starling_grey_wolf LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(starling 0.1 REQUIRED)
# MANIFEST: the build writes libgrey_wolf.manifest.json next to the library, and starling opens
# the library only when gwo is used (docs/writing-a-plugin.md, "Opened on first use").
starling_add_plugin(NAME grey_wolf SOURCES src/grey_wolf.cpp
                    REGISTER grey_wolf::register_components MANIFEST)

enable_testing()
add_test(NAME gwo_runs_next_to_spso
         COMMAND ${STARLING_EXECUTABLE} --plugin $<TARGET_FILE:grey_wolf>
                 run ${CMAKE_CURRENT_SOURCE_DIR}/experiment.yaml --threads 2
                 --out ${CMAKE_CURRENT_BINARY_DIR}/results-test)
set_tests_properties(gwo_runs_next_to_spso PROPERTIES PASS_REGULAR_EXPRESSION "gwo")
