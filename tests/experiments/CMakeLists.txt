# The experiment pipeline: seeds, the YAML format, the parallel and resumable runner, the
# results directory, the statistics and the tables.
starling_add_test(NAME experiments_tests
  SOURCES seed_test.cpp experiment_file_test.cpp statistics_test.cpp runner_test.cpp
          resume_test.cpp tables_test.cpp shard_merge_test.cpp limits_test.cpp
          damaged_results_test.cpp faults_test.cpp
  LIBRARIES starling::framework starling::algorithms yaml-cpp)
# resume_test.cpp runs the real executable (STARLING_EXECUTABLE) and kills it.
add_dependencies(experiments_tests starling)
# mpirun -n K starling run: built when the executable has the MPI runner (framework/mpi).
if(TARGET starling_mpi)
  starling_add_test(NAME mpi_tests SOURCES mpi_test.cpp
                    LIBRARIES starling::framework starling::algorithms yaml-cpp)
  target_compile_definitions(mpi_tests PRIVATE MPIEXEC_EXECUTABLE="${MPIEXEC_EXECUTABLE}")
  add_dependencies(mpi_tests starling)
endif()
# GCC 12 under -fsanitize=address,undefined -O2 reports a false -Wmaybe-uninitialized inside
# libstdc++'s std::regex (the std::function of its NFA states), which these two tests use.
if(STARLING_SANITIZE)
  set_source_files_properties(shard_merge_test.cpp mpi_test.cpp
                              PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
