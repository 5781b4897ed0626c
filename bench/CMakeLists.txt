# Google Benchmark programs. Speed targets live here, never in tests.
find_package(benchmark REQUIRED)
