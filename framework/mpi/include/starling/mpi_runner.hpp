#pragma once
// `mpirun -n K starling run X.yaml --out DIR`: an experiment's run matrix spread over the ranks
// of an MPI job. Rank 0 hands runs out one at a time as ranks ask for them (a long run holds up
// only the rank that runs it), is the only one that writes the results directory, and runs runs
// itself on its own threads as every rank does (RunnerOptions::threads each). The directory is
// the one `starling run X.yaml --threads 1` writes, byte for byte apart from timing fields, for
// every K: each run's numbers depend only on its seed, and rank 0 writes the lines each rank
// made, then puts them in index order at the end. While it runs, DIR/ranks.json says which rank
// (host, pid) runs which runs, so that after a rank dies and the job is stopped, `--resume`
// names what was lost, and runs it again.

#include "starling/experiment/runner.hpp"
#include "starling/mpi_session.hpp"

namespace starling::mpi {

// Collective: every rank calls it with the same experiment and options (options.shard must be
// empty, and options.output_directory set). Errors (a bad experiment on any rank, a rank that
// read another experiment file, a directory that cannot be written, a run that throws on any
// rank) are thrown as starling::Error on every rank, with the same message. Rank 0's outcome
// counts the runs of the whole job; the other ranks' count the runs each did.
RunnerOutcome run_experiment(const Experiment& experiment, const Registry& registry,
                             const RunnerOptions& options, const Session& session);

}  // namespace starling::mpi
