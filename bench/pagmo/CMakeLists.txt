# The cross-check of starling's algorithms against their pagmo2 twins (docs/algorithms.md,
# "Cross-check with pagmo2"). A program that prints a table, not a Google Benchmark timing.
starling_add_benchmark(NAME pagmo_crosscheck SOURCES crosscheck.cpp
  LIBRARIES starling::pagmo starling::algorithms starling::problems starling::framework)
