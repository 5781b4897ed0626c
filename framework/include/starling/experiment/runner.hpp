#pragma once
// Runs an experiment's matrix on a pool of threads and writes the results directory of
// docs/results-format.md as it goes.
//
// Each run is single-threaded and works on its own copy of the problem (AnyProblem copies are
// deep), its own encoding and its own Random seeded with the run's derived seed, so a run's
// numbers do not depend on the number of threads or on the order runs finish in. Each finished
// run is appended to runs.jsonl as one line, written whole and flushed, so a kill loses only the
// runs in progress; --resume (RunnerOptions::resume) redoes exactly those.

#include "starling/core/solve.hpp"
#include "starling/experiment/experiment.hpp"
#include "starling/experiment/progress.hpp"
#include "starling/experiment/shard.hpp"

#include <atomic>
#include <filesystem>
#include <optional>
#include <ostream>

namespace starling {

struct RunRecord {
    RunSpec spec;
    std::string problem;    // label
    std::string algorithm;  // label
    RunResult result;
};

struct RunnerOptions {
    // Where to write the results directory; nothing is written when absent.
    std::optional<std::filesystem::path> output_directory;
    // Worker threads; 0 means one per hardware thread. Never more than the runs to do.
    std::size_t threads = 0;
    // Continue the results directory: keep its finished runs and do the others. The directory
    // must hold the same experiment (its manifest's resolved experiment is compared). Without
    // resume, an existing non-empty directory is an error.
    bool resume = false;
    // Run only this shard of the matrix (docs/cluster.md); its directory says so, and
    // `starling merge` joins the shards' directories.
    std::optional<Shard> shard;
    // Where progress goes, and how (see progress.hpp).
    std::ostream* log = nullptr;
    ProgressStyle progress = ProgressStyle::lines;
    // Keep every run's full result in memory and return it. Off for long experiments: the
    // records are on disk in runs.jsonl.
    bool keep_records = true;
    // Set (to a signal number, say) from elsewhere to stop: no new run starts, runs in progress
    // are abandoned at their next iteration (not written: --resume redoes them), and a line
    // being written is finished first. Read with relaxed atomics; a signal handler may set it.
    const std::atomic<int>* interrupt = nullptr;
};

struct RunnerOutcome {
    std::vector<RunRecord> records;  // runs done in this call, by index (when keep_records)
    std::size_t runs_total = 0;
    std::size_t runs_done_before = 0;  // found finished in the directory (--resume)
    std::size_t runs_done_now = 0;
    bool dropped_torn_line = false;  // --resume found and dropped a torn last line
    // What an MPI session before this one left in progress ("" for nothing).
    std::string left_in_progress;
    double wall_seconds = 0.0;
    int interrupted = 0;  // the value of *interrupt that stopped the runner early, or 0
};

// Builds every problem, algorithm and encoding of the experiment, and checks what needs them
// together (metric: error needs known optima), without running anything or touching the disk.
// Throws the error the runner would: a ConfigError naming the experiment file and its entry.
void check_experiment(const Experiment& experiment, const Registry& registry);

// Runs every run of the experiment that is not finished yet. Errors (a bad directory, a
// different experiment on --resume, a run that throws) are starling::Error; runs finished
// before an error stay on disk.
RunnerOutcome run_experiment_matrix(const Experiment& experiment, const Registry& registry,
                                    const RunnerOptions& options);

// The same, returning only the records (the first runner's interface).
std::vector<RunRecord> run_experiment(const Experiment& experiment, const Registry& registry,
                                      const RunnerOptions& options);

// The threads a runner uses for `requested` (0: all hardware threads) and `runs` runs to do.
std::size_t runner_threads(std::size_t requested, std::size_t runs);

// A results directory name for an experiment started now: results/<name>-<YYYYmmdd-HHMMSS>.
std::filesystem::path default_output_directory(const Experiment& experiment);

}  // namespace starling
