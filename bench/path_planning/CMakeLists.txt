starling_add_benchmark(NAME path_planning_bench SOURCES path_cost_bench.cpp
  LIBRARIES starling::path_planning starling::algorithms)
