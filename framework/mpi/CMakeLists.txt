# starling_mpi: `mpirun -n K starling run X.yaml` (docs/cluster.md). The only code that includes
# mpi.h; its header does not, so MPI stays a private dependency of this library.
add_library(starling_mpi STATIC src/mpi_runner.cpp src/mpi_session.cpp)
add_library(starling::mpi ALIAS starling_mpi)
target_include_directories(starling_mpi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(starling_mpi PUBLIC starling::framework PRIVATE MPI::MPI_CXX starling_warnings)
# The C API only: no deprecated C++ bindings.
target_compile_definitions(starling_mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
