# framework: knows no algorithm, problem or plugin. Three layers, three libraries, each
# including only the layers above it (docs/architecture.md):
#   starling_core        concepts, Run, constraint rules, random source, termination, observers,
#                        parameters, registry, plugin loading, encodings
#   starling_experiment  experiment YAML, run matrix, runner (threads, shards, MPI ranks), results
#                        writer and reader, merging
#   starling_analysis    statistics (Boost.Math) and tables
# starling::framework is all three, for plugins and the executable.
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
configure_file(src/version_config.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/include/starling/version_config.hpp @ONLY)

# Shared, so that the executable and every plugin it loads use one framework.
add_library(starling_core SHARED
  src/core/types.cpp
  src/core/error.cpp
  src/core/random.cpp
  src/core/termination.cpp
  src/core/parameters.cpp
  src/core/registry.cpp
  src/core/encoding.cpp
  src/core/constraints.cpp
  src/core/problem.cpp
  src/core/run_settings.cpp
  src/core/run.cpp
  src/core/solve.cpp
  src/core/memory_limits.cpp
  src/core/plugin_loader.cpp
  src/core/plugin_manifest.cpp
  src/core/encodings/cartesian.cpp
  src/core/encodings/phase_angle.cpp
  src/core/encodings/spherical_chain.cpp
  src/core/encodings/hyperspherical.cpp
  src/core/encodings/register.cpp
  src/core/vector_math.cpp
  src/core/vector_versions.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
)
# Vector sines and cosines (SLEEF's deterministic functions, starling/core/vector_math.hpp): on
# x86-64 one file per vector width, each compiled for its instruction set and called only where
# the processor has it; elsewhere SLEEF's portable scalar function.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(starling_core PRIVATE src/core/vector_math_avx.cpp src/core/vector_math_avx512.cpp)
  set_source_files_properties(src/core/vector_math_avx.cpp PROPERTIES COMPILE_OPTIONS -mavx)
  set_source_files_properties(src/core/vector_math_avx512.cpp PROPERTIES COMPILE_OPTIONS -mavx512f)
  set_source_files_properties(src/core/vector_math.cpp PROPERTIES
                              COMPILE_DEFINITIONS STARLING_X86_VECTOR_MATH=1)
endif()
target_include_directories(starling_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(starling_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt yaml-cpp Threads::Threads
  PRIVATE starling_warnings PkgConfig::SLEEF ${CMAKE_DL_LIBS})
target_compile_features(starling_core PUBLIC cxx_std_20)

add_library(starling_experiment SHARED
  src/experiment/yaml_reading.cpp
  src/experiment/metric.cpp
  src/experiment/experiment.cpp
  src/experiment/runner.cpp
  src/experiment/run_matrix.cpp
  src/experiment/results_directory.cpp
  src/experiment/shard.cpp
  src/experiment/merge.cpp
  src/experiment/mpi_environment.cpp
  src/experiment/progress.cpp
  src/experiment/results.cpp
)
target_link_libraries(starling_experiment PUBLIC starling_core PRIVATE starling_warnings)

add_library(starling_analysis SHARED
  src/analysis/statistics.cpp
  src/analysis/analysis.cpp
  src/analysis/tables.cpp
)
target_link_libraries(starling_analysis PUBLIC starling_experiment PRIVATE starling_warnings)

foreach(layer core experiment analysis)
  set_target_properties(starling_${layer} PROPERTIES
    EXPORT_NAME ${layer}
    OUTPUT_NAME starling_${layer}
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  add_library(starling::${layer} ALIAS starling_${layer})
endforeach()

add_library(starling_framework INTERFACE)
target_link_libraries(starling_framework INTERFACE starling_core starling_experiment
                                                   starling_analysis)
# A plugin built against starling, out of tree too, gets the project's -ffp-contract=off: with
# -march=native or an AVX-512 copy (core/vector_versions.hpp) GCC would otherwise fuse its
# a * b + c into one multiply-add, and its results would differ between machines.
target_compile_options(starling_framework INTERFACE -ffp-contract=off)
set_target_properties(starling_framework PROPERTIES EXPORT_NAME framework)
add_library(starling::framework ALIAS starling_framework)

# The MPI runner, in its own library so that nothing else includes mpi.h; built when MPI is
# found (STARLING_WITH_MPI, on by default), never required.
if(STARLING_MPI_FOUND)
  add_subdirectory(mpi)
endif()
