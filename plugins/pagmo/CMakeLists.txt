# pagmo: a two-way bridge to pagmo2 (Debian's libpagmo-dev). pagmo's algorithms become starling
# optimizers (pagmo-de, pagmo-cmaes, ...), pagmo's CEC2013/CEC2014 suites become starling
# problems (cec2014-f1 ...), and any starling problem can be handed to pagmo as a user-defined
# problem. docs/pagmo.md describes it.
#
# Debian installs pagmo-config.cmake, so the package is found as `pagmo` (config mode) and the
# imported target is Pagmo::pagmo.
find_package(pagmo 2.18 CONFIG REQUIRED)

# Vector ISA: Debian builds libpagmo for the baseline of the architecture (x86-64: SSE2, no AVX).
# Eigen's heap allocation follows the ISA flags of each translation unit, and pagmo's cmaes/xnes
# keep Eigen matrices that are allocated inside the library and freed in our code (or the
# reverse). With -march=native (AVX) Eigen aligns its blocks to 32 bytes by hand (an offset
# malloc, the real pointer stored before the block), which libpagmo's plain free() cannot
# release: cmaes crashes on destruction. Pinning the alignment is not enough (with AVX Eigen's
# default alignment stays 32, and so does its hand-made allocator): a build that injects vector
# ISA flags globally must also say that malloc's 16 bytes are all Eigen may assume,
# -DEIGEN_MAX_ALIGN_BYTES=16 -DEIGEN_MALLOC_ALREADY_ALIGNED=1 (the `native` preset does), or it
# is refused here. starling/pagmo/isa_guard.hpp checks both at compile time for every file that
# includes pagmo's headers.
foreach(flags_variable CMAKE_CXX_FLAGS CMAKE_CXX_FLAGS_RELEASE CMAKE_CXX_FLAGS_RELWITHDEBINFO
                       CMAKE_CXX_FLAGS_DEBUG)
  set(all_flags "${CMAKE_CXX_FLAGS} ${${flags_variable}}")
  if("${${flags_variable}}" MATCHES "-march=|-mavx|-mtune=native"
     AND NOT (all_flags MATCHES "-DEIGEN_MAX_ALIGN_BYTES=16"
              AND all_flags MATCHES "-DEIGEN_MALLOC_ALREADY_ALIGNED=1"))
    message(FATAL_ERROR
      "${flags_variable} contains a vector ISA flag ('${${flags_variable}}') but Eigen's heap "
      "allocation is not pinned to Debian's libpagmo's: add -DEIGEN_MAX_ALIGN_BYTES=16 "
      "-DEIGEN_MALLOC_ALREADY_ALIGNED=1 to CMAKE_CXX_FLAGS (as the `native` preset does), or drop "
      "the flag. Otherwise pagmo's cmaes crashes on destruction (its Eigen matrices cross the "
      "library boundary).")
  endif()
endforeach()

add_library(starling_pagmo
  src/problem_adapter.cpp
  src/run_problem.cpp
  src/cec_problem.cpp
  src/algorithm_catalogue.cpp
  src/catalogue/recipe_helpers.cpp
  src/catalogue/swarms.cpp
  src/catalogue/differential_evolution.cpp
  src/catalogue/genetic_algorithm.cpp
  src/catalogue/evolution_strategies.cpp
  src/catalogue/harmony_search.cpp
  src/pagmo_optimizer.cpp
  src/register.cpp
)
add_library(starling::pagmo ALIAS starling_pagmo)
target_include_directories(starling_pagmo PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# Pagmo::pagmo is PUBLIC: the adapter's header (a pagmo UDP) is meant to be used with pagmo.
target_link_libraries(starling_pagmo
  PUBLIC starling::framework Pagmo::pagmo
  PRIVATE starling_warnings)

# With a manifest: `starling` opens this plugin, and libpagmo with it, only when a pagmo
# component is used (a third of the memory of a run that uses none).
starling_builtin_plugin(TARGET starling_pagmo REGISTER starling::pagmo_bridge::register_components
                        MANIFEST)
