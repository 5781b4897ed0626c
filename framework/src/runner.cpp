#include "starling/runner.hpp"

#include "starling/error.hpp"
#include "starling/memory_limits.hpp"
#include "starling/observer.hpp"
#include "starling/results.hpp"
#include "starling/statistics.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <ctime>
#include <exception>
#include <mutex>
#include <new>
#include <thread>

namespace starling {

namespace {

using nlohmann::json;

std::string utc_now() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", utc);
}

// The first place two JSON values differ, as a JSON pointer ("/algorithms/0/parameters/c1").
std::string first_difference(const json& a, const json& b) {
    const json patch = json::diff(a, b);
    if (patch.empty()) return "";
    return patch.front().value("path", std::string("/"));
}

// What a results directory already holds when the runner starts.
struct ExistingResults {
    std::vector<json> records;
    std::string started;
    bool torn = false;
};

// A directory a runner was killed in before it wrote manifest.json: nothing in it but the
// problems/ folder with its files, an empty runs.jsonl and temporary files. No run finished
// there, so --resume may start it afresh.
bool killed_before_manifest(const std::filesystem::path& dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        if (name == "problems" && entry.is_directory()) {
            for (const auto& file : fs::directory_iterator(entry.path(), ec)) {
                const auto ext = file.path().extension();
                if (!file.is_regular_file() || (ext != ".json" && ext != ".tmp")) return false;
            }
        } else if (name == "runs.jsonl") {
            if (!entry.is_regular_file() || fs::file_size(entry.path(), ec) != 0) return false;
        } else if (entry.path().extension() != ".tmp") {
            return false;
        }
    }
    return !ec;
}

// Checks that the runner may write into dir (creating it when needed) and, on resume, that it
// holds this experiment. Returns the original start time ("" for a new directory).
std::string open_directory(const Experiment& experiment, const std::filesystem::path& dir,
                           bool resume) {
    namespace fs = std::filesystem;
    if (fs::exists(dir) && !fs::is_directory(dir))
        throw Error(fmt::format("{} exists and is not a directory", dir.string()));
    const bool empty = !fs::exists(dir) || fs::is_empty(dir);
    if (empty) {
        fs::create_directories(dir / "problems");
        return "";
    }
    if (!resume)
        throw Error(
            fmt::format("{} already holds results; pass --resume to finish that "
                        "experiment there, or choose another --out",
                        dir.string()));
    const auto manifest_path = dir / "manifest.json";
    if (!fs::exists(manifest_path) && killed_before_manifest(dir)) {
        fs::create_directories(dir / "problems");
        return "";
    }
    if (!fs::exists(manifest_path))
        throw Error(
            fmt::format("cannot resume {}: it is not empty and has no manifest.json, so "
                        "it is not a starling results directory",
                        dir.string()));
    const json manifest = results::read_json_file(manifest_path);
    if (!manifest.contains("experiment") || manifest.value("format", 0) != results::format_version)
        throw Error(fmt::format("cannot resume {}: manifest.json is not of format {}", dir.string(),
                                results::format_version));
    const json before = results::comparable_experiment(manifest["experiment"]);
    const json now = results::comparable_experiment(to_json(experiment));
    if (before != now)
        throw Error(fmt::format(
            "cannot resume {}: it holds another experiment (they differ at {}); run the "
            "experiment it was started with ({}), or write to a new directory",
            dir.string(), first_difference(before, now),
            manifest["experiment"].value("file", std::string("unknown file"))));
    return manifest.value("started", std::string());
}

// The finished runs in dir/runs.jsonl, checked against the run matrix; a torn last line is cut
// off the file so that appending continues after the last whole line.
ExistingResults load_finished_runs(const Experiment& experiment, const std::filesystem::path& dir,
                                   const std::vector<RunSpec>& specs) {
    namespace fs = std::filesystem;
    ExistingResults existing;
    const auto jsonl = dir / "runs.jsonl";
    results::JsonlContents contents = results::read_jsonl(jsonl);
    existing.torn = contents.torn_tail;
    if (contents.torn_tail) fs::resize_file(jsonl, contents.valid_bytes);  // drop the torn line
    std::vector<char> seen(specs.size(), 0);
    for (json& r : contents.records) {
        const auto index = r.value("index", std::uint64_t(specs.size()));
        const bool matches =
            index < specs.size() &&
            r.value("problem", std::string()) == experiment.problems[specs[index].problem].label &&
            r.value("algorithm", std::string()) ==
                experiment.algorithms[specs[index].algorithm].label &&
            r.value("run", std::uint64_t(-1)) == specs[index].run &&
            r.value("seed", std::uint64_t(0)) == specs[index].seed;
        if (!matches)
            throw Error(
                fmt::format("cannot resume {}: runs.jsonl has a record (index {}) that "
                            "is not a run of this experiment",
                            dir.string(), r.value("index", -1)));
        if (seen[index]++)
            throw Error(fmt::format("cannot resume {}: runs.jsonl holds run index {} twice",
                                    dir.string(), index));
        existing.records.push_back(std::move(r));
    }
    return existing;
}

}  // namespace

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

namespace {

// Thrown out of a run by InterruptWatch when the runner is asked to stop.
struct RunInterrupted {};

class InterruptWatch final : public Observer {
  public:
    explicit InterruptWatch(const std::atomic<int>* flag) : flag_(flag) {}
    Verdict on_iteration(const Progress&) override {
        if (flag_ && flag_->load(std::memory_order_relaxed) != 0) throw RunInterrupted{};
        return Verdict::proceed;
    }

  private:
    const std::atomic<int>* flag_;
};

struct Components {
    std::vector<AnyProblem> problems;
    std::vector<AnyOptimizer> optimizers;
};

// Every problem and algorithm of the experiment, built, with each encoding built on each
// problem once.
Components build_components(const Experiment& experiment, const Registry& registry) {
    // A component's own error (a GA's elites >= population, a shift of the wrong size) is tied to
    // the entry of the experiment file it came from; a ConfigError already names its place (a
    // scenario file, say) and is kept as it is.
    const auto at_entry = [&](const std::string& key, auto&& build) {
        try {
            return build();
        } catch (const ConfigError&) {
            throw;
        } catch (const Error& e) {
            throw ConfigError({experiment.file.string(), key}, e.what());
        }
    };
    const ProblemContext context = problem_context(experiment);
    Components built;
    std::vector<AnyProblem>& prototypes = built.problems;
    for (std::size_t p = 0; p < experiment.problems.size(); ++p)
        prototypes.push_back(at_entry(fmt::format("problems[{}]", p), [&] {
            return make_problem(registry, experiment.problems[p], context);
        }));
    std::vector<AnyOptimizer>& optimizers = built.optimizers;
    for (std::size_t a = 0; a < experiment.algorithms.size(); ++a)
        optimizers.push_back(at_entry(fmt::format("algorithms[{}]", a), [&] {
            return make_optimizer(registry, experiment.algorithms[a]);
        }));
    if (experiment.statistics.metric == "error")
        for (std::size_t p = 0; p < prototypes.size(); ++p)
            if (!prototypes[p].known_optimum())
                throw ConfigError(
                    {experiment.file.string(), "statistics.metric"},
                    fmt::format("metric 'error' needs a known optimum, and problem "
                                "'{}' ({}) has none; use metric: fitness",
                                experiment.problems[p].label, experiment.problems[p].name));
    for (std::size_t p = 0; p < prototypes.size(); ++p)
        for (std::size_t a = 0; a < experiment.algorithms.size(); ++a) {
            const AlgorithmSetup& setup = experiment.algorithms[a];
            const AnyEncoding encoding = at_entry(fmt::format("algorithms[{}].encoding", a), [&] {
                return make_encoding(registry, setup.encoding, setup.encoding_parameters,
                                     prototypes[p]);
            });
            require_population_memory(setup.parameters, encoding.genotype_dimension(),
                                      experiment.file.string(), fmt::format("algorithms[{}].", a),
                                      fmt::format("problem '{}' through encoding '{}'",
                                                  experiment.problems[p].label, setup.encoding));
        }
    return built;
}

}  // namespace

void check_experiment(const Experiment& experiment, const Registry& registry) {
    (void)build_components(experiment, registry);
}

RunnerOutcome run_experiment_matrix(const Experiment& experiment, const Registry& registry,
                                    const RunnerOptions& options) {
    const auto session_start = std::chrono::steady_clock::now();
    RunnerOutcome outcome;
    const std::vector<RunSpec> specs = expand_runs(experiment);
    outcome.runs_total = specs.size();

    // Everything that can fail on a bad configuration happens before any run starts.
    const Components components = build_components(experiment, registry);
    const std::vector<AnyProblem>& prototypes = components.problems;
    const std::vector<AnyOptimizer>& optimizers = components.optimizers;

    const std::optional<std::filesystem::path>& dir = options.output_directory;
    ExistingResults existing;
    std::unique_ptr<results::JsonlAppender> appender;
    if (dir) {
        const std::string started = open_directory(experiment, *dir, options.resume);
        // The lock is taken before the finished runs are read, so no other process can append
        // between the reading and the writing.
        appender = std::make_unique<results::JsonlAppender>(*dir / "runs.jsonl");
        existing = load_finished_runs(experiment, *dir, specs);
        existing.started = started;
        std::filesystem::create_directories(*dir / "problems");
        for (std::size_t p = 0; p < prototypes.size(); ++p)
            results::write_file_atomically(
                *dir / "problems" / results::problem_file_name(experiment.problems[p].label),
                results::problem_description(experiment.problems[p], prototypes[p])
                        .dump(2, ' ', false, json::error_handler_t::replace) +
                    "\n");
        if (existing.started.empty()) existing.started = utc_now();
    }
    outcome.runs_done_before = existing.records.size();
    outcome.dropped_torn_line = existing.torn;

    std::vector<char> finished(specs.size(), 0);
    for (const json& r : existing.records)
        finished[r["index"].get<std::size_t>()] = 1;
    std::vector<RunSpec> pending;
    for (const RunSpec& s : specs)
        if (!finished[s.index]) pending.push_back(s);

    const std::size_t threads = runner_threads(options.threads, pending.size());
    if (dir)
        results::write_file_atomically(
            *dir / "manifest.json",
            results::manifest(experiment, threads, existing.started, std::nullopt)
                    .dump(2, ' ', false, json::error_handler_t::replace) +
                "\n");

    ProgressReport progress(options.log, options.progress, specs.size(), outcome.runs_done_before);
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr first_error;
    std::mutex mutex;  // guards the appender, the records and first_error
    std::vector<RunRecord> records;

    const auto interrupted = [&] {
        return options.interrupt && options.interrupt->load(std::memory_order_relaxed) != 0;
    };
    auto worker = [&]() {
        // This thread's own copies of the problems, made on first use.
        std::vector<std::optional<AnyProblem>> problems(prototypes.size());
        InterruptWatch watch(options.interrupt);
        while (!failed && !interrupted()) {
            const std::size_t i = next++;
            if (i >= pending.size()) return;
            const RunSpec& spec = pending[i];
            try {
                auto& problem = problems[spec.problem];
                if (!problem) {
                    std::lock_guard lock(mutex);  // the prototype is only read, but stay simple
                    problem = prototypes[spec.problem];
                }
                const AlgorithmSetup& algorithm = experiment.algorithms[spec.algorithm];
                const AnyEncoding encoding = make_encoding(registry, algorithm.encoding,
                                                           algorithm.encoding_parameters, *problem);
                RunResult result = solve(*problem, encoding, optimizers[spec.algorithm],
                                         run_termination(experiment, spec), spec.seed, {&watch}, {},
                                         algorithm.label, experiment.trace_every);
                std::string line;
                if (appender)
                    line = results::run_record(experiment, spec, result, experiment.trace_every)
                               .dump(-1, ' ', false, json::error_handler_t::replace) +
                           "\n";
                {
                    std::lock_guard lock(mutex);
                    if (appender) appender->append(line);
                    if (options.keep_records)
                        records.push_back({spec, experiment.problems[spec.problem].label,
                                           algorithm.label, std::move(result)});
                    ++outcome.runs_done_now;
                }
                progress.run_finished();
            } catch (const RunInterrupted&) {
                return;  // abandoned, not written: --resume does it again
            } catch (const std::bad_alloc&) {
                std::lock_guard lock(mutex);
                if (!first_error)
                    first_error = std::make_exception_ptr(Error(fmt::format(
                        "run {} ({} x {}, run {}, seed {}) ran out of memory (the system refused "
                        "an allocation); the runs finished before it are kept: free memory or "
                        "use fewer threads, then --resume",
                        spec.index, experiment.problems[spec.problem].label,
                        experiment.algorithms[spec.algorithm].label, spec.run, spec.seed)));
                failed = true;
            } catch (const std::exception& e) {
                std::lock_guard lock(mutex);
                if (!first_error)
                    first_error = std::make_exception_ptr(
                        Error(fmt::format("run {} ({} x {}, run {}, seed {}) failed: {}",
                                          spec.index, experiment.problems[spec.problem].label,
                                          experiment.algorithms[spec.algorithm].label, spec.run,
                                          spec.seed, e.what())));
                failed = true;
            } catch (...) {
                std::lock_guard lock(mutex);
                if (!first_error) first_error = std::current_exception();
                failed = true;
            }
        }
    };
    if (threads == 1) {
        worker();
    } else {
        std::vector<std::thread> pool;
        for (std::size_t t = 0; t < threads; ++t)
            pool.emplace_back(worker);
        for (auto& t : pool)
            t.join();
    }
    progress.finish();
    if (first_error) std::rethrow_exception(first_error);
    if (interrupted()) {
        // The finished runs are in runs.jsonl; manifest.json keeps no finish time, so the
        // directory reads as partial until --resume completes it.
        outcome.interrupted = options.interrupt->load();
        outcome.wall_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - session_start).count();
        return outcome;
    }

    if (dir) {
        // runs.jsonl is the record of truth: runs.csv is rebuilt from it, sorted by index.
        results::JsonlContents all = results::read_jsonl(*dir / "runs.jsonl");
        results::write_file_atomically(*dir / "runs.csv", results::csv_from_records(all.records));
        results::write_file_atomically(
            *dir / "manifest.json",
            results::manifest(experiment, threads, existing.started, utc_now())
                    .dump(2, ' ', false, json::error_handler_t::replace) +
                "\n");
    }
    std::sort(records.begin(), records.end(),
              [](const RunRecord& a, const RunRecord& b) { return a.spec.index < b.spec.index; });
    outcome.records = std::move(records);
    outcome.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - session_start).count();
    return outcome;
}

std::vector<RunRecord> run_experiment(const Experiment& experiment, const Registry& registry,
                                      const RunnerOptions& options) {
    return run_experiment_matrix(experiment, registry, options).records;
}

}  // namespace starling
