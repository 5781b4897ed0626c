#pragma once
// Whether this process is a rank of an MPI job, read from the environment its launcher sets
// (mpirun of Open MPI or MPICH, Slurm's srun), without calling MPI: a starling built without MPI
// uses it to refuse to run one whole experiment per rank, and one built with MPI to decide
// whether to initialise it at all.

#include <cstddef>
#include <optional>

namespace starling {

// The number of ranks of the job this process was launched in, or nothing when it was not
// launched by an MPI launcher.
std::optional<std::size_t> mpi_job_size_from_environment();

}  // namespace starling
