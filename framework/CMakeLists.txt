# framework: concepts, run machinery, registry, configuration, encodings. Knows no algorithm,
# problem or plugin.
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
configure_file(src/version_config.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/include/starling/version_config.hpp @ONLY)

# Shared, so that the executable and every plugin it loads use one framework.
add_library(starling_framework SHARED
  src/types.cpp
  src/error.cpp
  src/random.cpp
  src/termination.cpp
  src/parameters.cpp
  src/registry.cpp
  src/encoding.cpp
  src/constraints.cpp
  src/problem.cpp
  src/run_settings.cpp
  src/run.cpp
  src/solve.cpp
  src/memory_limits.cpp
  src/plugin_loader.cpp
  src/yaml_reading.cpp
  src/metric.cpp
  src/experiment.cpp
  src/runner.cpp
  src/run_matrix.cpp
  src/results_directory.cpp
  src/shard.cpp
  src/merge.cpp
  src/mpi_environment.cpp
  src/progress.cpp
  src/results.cpp
  src/statistics.cpp
  src/analysis.cpp
  src/tables.cpp
  src/encodings/cartesian.cpp
  src/encodings/phase_angle.cpp
  src/encodings/spherical_chain.cpp
  src/encodings/hyperspherical.cpp
  src/encodings/register.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp
)
add_library(starling::framework ALIAS starling_framework)
target_include_directories(starling_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(starling_framework
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt yaml-cpp Threads::Threads
  PRIVATE starling_warnings ${CMAKE_DL_LIBS})
set_target_properties(starling_framework PROPERTIES
  EXPORT_NAME framework
  OUTPUT_NAME starling_framework
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_features(starling_framework PUBLIC cxx_std_20)

# The MPI runner, in its own library so that nothing else includes mpi.h; built when MPI is
# found (STARLING_WITH_MPI, on by default), never required.
if(STARLING_MPI_FOUND)
  add_subdirectory(mpi)
endif()
