cmake_minimum_required(VERSION 3.25)
project(starling VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(STARLING_WERROR "Treat warnings as errors" OFF)
option(STARLING_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STARLING_BUILD_TESTS "Build the test suite" ON)
option(STARLING_BUILD_BENCH "Build the Google Benchmark programs" ON)

# Warnings for our own targets only (third-party headers are included as SYSTEM by their targets).
add_library(starling_warnings INTERFACE)
target_compile_options(starling_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                   -Wno-missing-field-initializers
                                                   $<$<BOOL:${STARLING_WERROR}>:-Werror>)
if(STARLING_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

include(cmake/StarlingPlugins.cmake)

# The project version and the git commit are baked into the framework for manifests.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE STARLING_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT STARLING_GIT_COMMIT)
  set(STARLING_GIT_COMMIT "unknown")
endif()

add_subdirectory(framework)
add_subdirectory(problems)
add_subdirectory(algorithms)
add_subdirectory(plugins)
add_subdirectory(apps)

if(STARLING_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STARLING_BUILD_BENCH)
  add_subdirectory(bench)
endif()
