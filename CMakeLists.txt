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
option(STARLING_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang; the fuzz preset)" OFF)
option(STARLING_WITH_MPI "Build the MPI runner (mpirun -n K starling run) when MPI is found" ON)

# Warnings for our own targets only (third-party headers are included as SYSTEM by their targets).
add_library(starling_warnings INTERFACE)
target_compile_options(starling_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                   -Wno-missing-field-initializers
                                                   $<$<BOOL:${STARLING_WERROR}>:-Werror>)
# Two flags for the same bits on every machine, and for speed:
# - -ffp-contract=off: GCC's default in C++ fuses a * b + c into one multiply-add wherever the
#   target has FMA, which rounds once instead of twice. The baseline x86-64 has none, but a
#   function compiled for AVX-512 (core/vector_versions.hpp) or a -march=native build does.
# - -fno-math-errno: nothing in starling reads errno after a math function. Without it GCC keeps
#   a branch and a libm call behind every sqrt, for errno's sake, and vectorises no loop that
#   takes one. IEEE sqrt is correctly rounded either way: the same bits.
add_compile_options(-ffp-contract=off -fno-math-errno)
if(STARLING_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  # Under -fsanitize=address Eigen stops trusting malloc's 16-byte alignment and switches to its
  # own aligned allocator, so Eigen objects made inside an uninstrumented library (Debian's
  # libpagmo: cmaes, xnes) are freed the wrong way by our code and crash. glibc's and ASan's
  # malloc both return 16-byte-aligned blocks on 64-bit Linux: say so, for every target alike.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(STARLING_FUZZ)
  # Coverage for libFuzzer in every target; only the harnesses link its main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
# SLEEF (Debian's libsleef-dev) ships a pkg-config file, no CMake package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)
# MPI is optional: without it everything builds, and `starling run --shard` still splits an
# experiment for a batch scheduler.
set(STARLING_MPI_FOUND OFF)
if(STARLING_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    set(STARLING_MPI_FOUND ON)
    message(STATUS "starling: MPI ${MPI_CXX_VERSION} found: building the MPI runner")
  else()
    message(STATUS "starling: MPI not found: building without the MPI runner (--shard works)")
  endif()
endif()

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
# Built-in plugins with MANIFEST get theirs written by this build's tool (apps/plugin_manifest).
set(STARLING_PLUGIN_MANIFEST_TARGET starling_plugin_manifest)
add_subdirectory(plugins)
add_subdirectory(apps)
add_subdirectory(python)

if(STARLING_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STARLING_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(STARLING_BUILD_TESTS OR STARLING_FUZZ)
  add_subdirectory(fuzz)
endif()

# --- installation: headers, libraries, the executable, built-in plugins, a CMake package ---
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(STARLING_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/starling/plugins)
set(STARLING_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/starling)

install(DIRECTORY framework/include/ algorithms/include/ problems/include/
                  plugins/path_planning/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/framework/include/starling/version_config.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/starling)
install(TARGETS starling_core starling_experiment starling_analysis starling_framework
                starling_algorithms starling_problems starling_path_planning
                starling_warnings
        EXPORT starlingTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS starling RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY DESTINATION ${STARLING_PLUGIN_INSTALL_DIR})
get_property(_builtin_plugins GLOBAL PROPERTY STARLING_BUILTIN_PLUGIN_TARGETS)
if(_builtin_plugins)
  install(TARGETS ${_builtin_plugins} LIBRARY DESTINATION ${STARLING_PLUGIN_INSTALL_DIR})
endif()
install(TARGETS starling_plugin_manifest RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The installed plugins' RPATH differs from the build tree's, so their bytes do too: each one
# that has a manifest gets it written again, from the installed files.
get_property(_manifest_plugins GLOBAL PROPERTY STARLING_BUILTIN_PLUGIN_MANIFESTS)
foreach(_library IN LISTS _manifest_plugins)
  install(CODE "execute_process(
    COMMAND \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/starling-plugin-manifest\"
            \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${STARLING_PLUGIN_INSTALL_DIR}/${_library}\"
    COMMAND_ERROR_IS_FATAL ANY)")
endforeach()
install(DIRECTORY configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/starling/configs)
if(EXISTS ${PROJECT_SOURCE_DIR}/tools/report)
  install(DIRECTORY tools/report/ DESTINATION ${CMAKE_INSTALL_DATADIR}/starling/report
          PATTERN "__pycache__" EXCLUDE)
endif()
install(EXPORT starlingTargets NAMESPACE starling:: DESTINATION ${STARLING_CMAKE_INSTALL_DIR})
configure_package_config_file(cmake/starlingConfig.cmake.in
  ${PROJECT_BINARY_DIR}/starlingConfig.cmake
  INSTALL_DESTINATION ${STARLING_CMAKE_INSTALL_DIR}
  PATH_VARS CMAKE_INSTALL_BINDIR STARLING_PLUGIN_INSTALL_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/starlingConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/starlingConfig.cmake
              ${PROJECT_BINARY_DIR}/starlingConfigVersion.cmake
              cmake/StarlingPlugins.cmake
        DESTINATION ${STARLING_CMAKE_INSTALL_DIR})
