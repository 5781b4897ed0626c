# The cross-check of starling's algorithms against their pagmo2 twins (docs/algorithms.md,
# "Cross-check with pagmo2"). A program that prints a table, not a Google Benchmark timing.
starling_add_benchmark(NAME pagmo_crosscheck SOURCES crosscheck.cpp
  LIBRARIES starling::pagmo starling::algorithms starling::problems starling::framework)

# What the bridge costs against a UDP written directly against pagmo's API (docs/performance.md).
if(TARGET starling::path_planning)
  starling_add_benchmark(NAME pagmo_bridge_overhead SOURCES bridge_overhead.cpp
    LIBRARIES starling::pagmo starling::path_planning starling::framework)
endif()
