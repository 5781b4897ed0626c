#include "starling/experiment/runner.hpp"

#include "starling/core/error.hpp"
#include "starling/experiment/results.hpp"
#include "starling/experiment/results_directory.hpp"
#include "starling/experiment/run_matrix.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <mutex>
#include <ostream>
#include <thread>

namespace starling {

std::size_t runner_threads(std::size_t requested, std::size_t runs) {
    std::size_t threads = requested ? requested : std::thread::hardware_concurrency();
    threads = std::max<std::size_t>(1, threads);
    return std::max<std::size_t>(1, std::min(threads, runs));
}

std::filesystem::path default_output_directory(const Experiment& experiment) {
    const std::time_t now = std::time(nullptr);
    std::tm local{};
    localtime_r(&now, &local);
    const std::string stem =
        results::safe_file_stem(fmt::format("{}-{:%Y%m%d-%H%M%S}", experiment.name, local));
    std::filesystem::path dir = std::filesystem::path("results") / stem;
    for (int i = 2; std::filesystem::exists(dir); ++i)
        dir = std::filesystem::path("results") / fmt::format("{}-{}", stem, i);
    return dir;
}

void check_experiment(const Experiment& experiment, const Registry& registry) {
    (void)RunMatrix(experiment, registry);
}

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The runs still to do, and the results directory they go to (none without an output
// directory).
struct PendingWork {
    std::unique_ptr<ResultsDirectory> directory;
    std::vector<RunSpec> runs;
};

// Opens the results directory (resuming it if asked) and lists the runs it still lacks, noting
// in `outcome` what it found there; without a directory, every run of the matrix in the shard.
PendingWork find_pending_work(const RunMatrix& matrix, const RunnerOptions& options,
                              RunnerOutcome& outcome) {
    PendingWork work;
    if (options.output_directory) {
        work.directory = std::make_unique<ResultsDirectory>(matrix, *options.output_directory,
                                                            options.resume, options.shard);
        work.runs = work.directory->pending();
        outcome.runs_done_before = work.directory->done_before();
        outcome.dropped_torn_line = work.directory->dropped_torn_line();
        outcome.left_in_progress = work.directory->interrupted();
        if (options.log && !outcome.left_in_progress.empty())
            *options.log << "starling run: " << outcome.left_in_progress << "\n";
    } else {
        for (const RunSpec& s : matrix.specs())
            if (!options.shard || options.shard->contains(s.index)) work.runs.push_back(s);
    }
    return work;
}

// Runs the pending runs on `threads` threads, appending each finished one to the directory and
// counting it in `outcome`; returns their records (with keep_records) in the order they
// finished. The first run that throws stops the pool and its error is thrown here.
std::vector<RunRecord> run_pending_work(const Experiment& experiment, const RunMatrix& matrix,
                                        PendingWork& work, std::size_t threads,
                                        const RunnerOptions& options, RunnerOutcome& outcome) {
    const std::size_t in_scope =
        options.shard ? options.shard->size(matrix.specs().size()) : matrix.specs().size();
    ProgressReport progress(options.log, options.progress, in_scope, outcome.runs_done_before);
    std::size_t next = 0;
    std::mutex next_mutex;
    std::string first_error;
    std::vector<RunRecord> records;
    RunPool pool;
    pool.with_lines = work.directory != nullptr;
    pool.interrupt = options.interrupt;
    pool.next = [&]() -> std::optional<RunSpec> {
        std::lock_guard lock(next_mutex);
        if (next >= work.runs.size()) return std::nullopt;
        return work.runs[next++];
    };
    pool.finished = [&](const RunSpec& spec, RunResult&& result, std::string&& line) {
        if (work.directory) work.directory->append(line);
        if (options.keep_records)
            records.push_back({spec, experiment.problems[spec.problem].label,
                               experiment.algorithms[spec.algorithm].label, std::move(result)});
        ++outcome.runs_done_now;
        progress.run_finished();
    };
    pool.failed = [&](const RunSpec& spec, const std::string& what) {
        first_error = fmt::format("{} failed: {}", matrix.describe(spec), what);
    };
    const bool failed = run_pool(matrix, threads, pool);
    progress.finish();
    if (failed) throw Error(first_error);
    return records;
}

}  // namespace

RunnerOutcome run_experiment_matrix(const Experiment& experiment, const Registry& registry,
                                    const RunnerOptions& options) {
    const auto session_start = std::chrono::steady_clock::now();
    RunnerOutcome outcome;
    // Everything that can fail on a bad configuration happens before any run starts.
    const RunMatrix matrix(experiment, registry);
    outcome.runs_total = matrix.specs().size();

    PendingWork work = find_pending_work(matrix, options, outcome);
    const std::size_t threads = runner_threads(options.threads, work.runs.size());
    if (work.directory) work.directory->start(threads);
    std::vector<RunRecord> records =
        run_pending_work(experiment, matrix, work, threads, options, outcome);
    if (options.interrupt && options.interrupt->load() != 0) {
        // The finished runs are in runs.jsonl; manifest.json keeps no finish time, so the
        // directory reads as partial until --resume completes it.
        outcome.interrupted = options.interrupt->load();
        outcome.wall_seconds = seconds_since(session_start);
        return outcome;
    }

    if (work.directory) work.directory->finish(threads);
    std::sort(records.begin(), records.end(),
              [](const RunRecord& a, const RunRecord& b) { return a.spec.index < b.spec.index; });
    outcome.records = std::move(records);
    outcome.wall_seconds = seconds_since(session_start);
    return outcome;
}

std::vector<RunRecord> run_experiment(const Experiment& experiment, const Registry& registry,
                                      const RunnerOptions& options) {
    return run_experiment_matrix(experiment, registry, options).records;
}

}  // namespace starling
