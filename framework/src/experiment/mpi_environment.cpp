#include "starling/experiment/mpi_environment.hpp"

#include <cstdlib>
#include <string>

namespace starling {

std::optional<std::size_t> mpi_job_size_from_environment() {
    // Open MPI's mpirun; MPICH's and Intel MPI's Hydra, and srun with PMI; srun with PMIx.
    for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
        const char* value = std::getenv(name);
        if (!value || !*value) continue;
        try {
            std::size_t used = 0;
            const unsigned long size = std::stoul(value, &used);
            if (used == std::string(value).size() && size >= 1) return std::size_t(size);
        } catch (const std::exception&) {
        }
    }
    if (std::getenv("PMIX_RANK")) return std::size_t(1);  // a rank, of a size not told
    return std::nullopt;
}

}  // namespace starling
