#include "commands.hpp"

#include "starling/analysis.hpp"
#include "starling/runner.hpp"
#include "starling/tables.hpp"

#include <fmt/format.h>
#include <boost/program_options.hpp>

#include <signal.h>
#include <unistd.h>

#include <atomic>

#include <iostream>

namespace po = boost::program_options;

namespace starling::cli {

namespace {

// SIGINT (Ctrl-C) and SIGTERM: the first asks the runner to stop cleanly (a line being written
// is finished; runs in progress are dropped and redone by --resume); the handler then resets,
// so a second one ends the process at once (at worst a torn last line, which --resume drops).
std::atomic<int> stop_signal{0};

extern "C" void request_stop(int signal) {
    stop_signal.store(signal);
}

void catch_stop_signals() {
    static_assert(std::atomic<int>::is_always_lock_free);
    struct sigaction action {};
    action.sa_handler = request_stop;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND | SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

}  // namespace

int command_run(const std::vector<std::string>& args, const Registry& registry) {
    po::options_description options(
        "starling run EXPERIMENT.yaml [--out DIR] [--threads N] [--resume] [--check]");
    options.add_options()("help,h", "show this help")(
        "out,o", po::value<std::string>(),
        "the results directory (default: results/<name>-<date>-<time>)")(
        "threads,j", po::value<std::size_t>()->default_value(0),
        "worker threads; 0: one per hardware thread")(
        "resume",
        "continue the results directory given by --out: keep its finished runs, do "
        "the rest")("check",
                    "read the file and build every problem, algorithm and encoding, then stop: "
                    "nothing runs, nothing is written")("quiet,q", "no progress output")(
        "experiment", po::value<std::string>(), "the experiment file (YAML)");
    po::positional_options_description positional;
    positional.add("experiment", 1);
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    po::notify(vm);
    if (vm.count("help") || !vm.count("experiment")) {
        std::cout
            << "Runs an experiment: every problem x algorithm x run of the YAML file, on all\n"
               "cores, into a results directory (runs.jsonl, runs.csv, manifest.json,\n"
               "problems/). A killed run continues with --resume. Then: starling stats DIR.\n"
               "Formats: docs/experiments.md and docs/results-format.md.\n\n"
            << options << "\n";
        return vm.count("help") ? 0 : 2;
    }
    const Experiment experiment = load_experiment(vm["experiment"].as<std::string>(), registry);
    if (vm.count("check")) {
        check_experiment(experiment, registry);
        fmt::print(
            "starling run --check: experiment '{}' is valid: {} runs ({} problems x {} "
            "algorithms x {})\n",
            experiment.name, expand_runs(experiment).size(), experiment.problems.size(),
            experiment.algorithms.size(), experiment.runs);
        return 0;
    }
    if (vm.count("resume") && !vm.count("out"))
        throw Error("--resume needs --out DIR: the results directory to continue");

    RunnerOptions runner;
    runner.output_directory = vm.count("out") ? std::filesystem::path(vm["out"].as<std::string>())
                                              : default_output_directory(experiment);
    runner.threads = vm["threads"].as<std::size_t>();
    runner.resume = vm.count("resume") > 0;
    runner.keep_records = false;  // everything is in runs.jsonl
    runner.log = &std::cerr;
    runner.progress = vm.count("quiet")            ? ProgressStyle::none
                      : isatty(STDERR_FILENO) == 1 ? ProgressStyle::bar
                                                   : ProgressStyle::lines;
    const std::size_t total = expand_runs(experiment).size();
    fmt::print(
        "starling run: experiment '{}', {} runs ({} problems x {} algorithms x {}), "
        "results in {}\n",
        experiment.name, total, experiment.problems.size(), experiment.algorithms.size(),
        experiment.runs, runner.output_directory->string());
    std::fflush(stdout);

    catch_stop_signals();
    runner.interrupt = &stop_signal;
    const RunnerOutcome outcome = run_experiment_matrix(experiment, registry, runner);
    if (outcome.interrupted) {
        const int signal = outcome.interrupted;
        std::cerr << fmt::format(
            "\nstarling run: stopped by {} after {} of {} runs ({} done now); they are kept in "
            "{}.\nContinue with: starling run {} --out {} --resume\n",
            signal == SIGINT    ? "SIGINT (Ctrl-C)"
            : signal == SIGTERM ? "SIGTERM"
                                : "a signal",
            outcome.runs_done_before + outcome.runs_done_now, total, outcome.runs_done_now,
            runner.output_directory->string(), vm["experiment"].as<std::string>(),
            runner.output_directory->string());
        return 128 + signal;
    }
    if (outcome.dropped_torn_line)
        fmt::print(
            "starling run: dropped a torn last line of runs.jsonl (an interrupted run, "
            "now done again)\n");
    fmt::print("starling run: {} runs done now, {} found done, in {:.1f} s on {} threads\n",
               outcome.runs_done_now, outcome.runs_done_before, outcome.wall_seconds,
               runner_threads(runner.threads, outcome.runs_done_now));

    try {
        const Analysis analysis = analyze(results::read_results(*runner.output_directory));
        fmt::print("\n{}", summary_table(analysis, TableOptions{}));
    } catch (const std::exception& e) {
        // The runs are done and on disk; only the summary could not be made.
        fmt::print("\nno summary: {}\n", e.what());
    }
    fmt::print("\nresults: {}\nstatistics and the paper's tables: starling stats {}\n",
               runner.output_directory->string(), runner.output_directory->string());
    return 0;
}

}  // namespace starling::cli
