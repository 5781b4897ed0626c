#include "commands.hpp"
#include "run_arguments.hpp"
#include "stop_signals.hpp"

#include "starling/analysis/analysis.hpp"
#include "starling/analysis/tables.hpp"
#include "starling/experiment/mpi_environment.hpp"
#include "starling/experiment/runner.hpp"

#include <fmt/format.h>
#include <boost/program_options.hpp>

#include <signal.h>

#include <iostream>
#include <sstream>

namespace po = boost::program_options;

namespace starling::cli {

RunArguments read_run_arguments(const std::vector<std::string>& args) {
    po::options_description options(
        "starling run EXPERIMENT.yaml [--out DIR] [--threads N] [--resume] [--shard I/N] "
        "[--check]");
    options.add_options()("help,h", "show this help")(
        "out,o", po::value<std::string>(),
        "the results directory (default: results/<name>-<date>-<time>)")(
        "threads,j", po::value<std::size_t>()->default_value(0),
        "worker threads (per rank under mpirun); 0: one per hardware thread")(
        "resume",
        "continue the results directory given by --out: keep its finished runs, do "
        "the rest")("shard", po::value<std::string>(),
                    "run only the I-th of N disjoint, balanced parts of the run matrix (a job "
                    "array); join the parts with starling merge")(
        "check",
        "read the file and build every problem, algorithm and encoding, then stop: "
        "nothing runs, nothing is written")("quiet,q", "no progress output")(
        "experiment", po::value<std::string>(), "the experiment file (YAML)");
    po::positional_options_description positional;
    positional.add("experiment", 1);
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    po::notify(vm);
    RunArguments a;
    if (vm.count("help") || !vm.count("experiment")) {
        std::ostringstream usage;
        usage << "Runs an experiment: every problem x algorithm x run of the YAML file, on all\n"
                 "cores, into a results directory (runs.jsonl, runs.csv, manifest.json,\n"
                 "problems/). A killed run continues with --resume. Then: starling stats DIR.\n"
                 "On a cluster: mpirun -n K starling run X.yaml --out DIR (one job over K\n"
                 "ranks), or --shard I/N per job and starling merge (docs/cluster.md).\n"
                 "Formats: docs/experiments.md and docs/results-format.md.\n\n"
              << options << "\n";
        a.help = true;
        a.asked_for_help = vm.count("help") > 0;
        a.usage = usage.str();
        return a;
    }
    a.experiment = vm["experiment"].as<std::string>();
    if (vm.count("out")) a.out = std::filesystem::path(vm["out"].as<std::string>());
    a.threads = vm["threads"].as<std::size_t>();
    a.resume = vm.count("resume") > 0;
    a.check = vm.count("check") > 0;
    a.quiet = vm.count("quiet") > 0;
    if (vm.count("shard")) a.shard = parse_shard(vm["shard"].as<std::string>());
    if (!a.check) {
        if (a.resume && !a.out)
            throw Error("--resume needs --out DIR: the results directory to continue");
        if (a.shard && !a.out)
            throw Error("--shard needs --out DIR: each shard writes its own results directory");
    }
    return a;
}

RunnerOptions runner_options(const RunArguments& a, const Experiment& experiment) {
    RunnerOptions runner;
    runner.output_directory = a.out ? *a.out : default_output_directory(experiment);
    runner.threads = a.threads;
    runner.resume = a.resume;
    runner.shard = a.shard;
    runner.keep_records = false;  // everything is in runs.jsonl
    runner.log = &std::cerr;
    runner.progress = a.quiet                      ? ProgressStyle::none
                      : isatty(STDERR_FILENO) == 1 ? ProgressStyle::bar
                                                   : ProgressStyle::lines;
    return runner;
}

void print_run_outcome(const RunnerOutcome& outcome, const std::filesystem::path& directory,
                       std::size_t threads, const std::string& where) {
    if (outcome.dropped_torn_line)
        fmt::print(
            "starling run: dropped a torn last line of runs.jsonl (an interrupted run, "
            "now done again)\n");
    fmt::print("starling run: {} runs done now, {} found done, in {:.1f} s on {}\n",
               outcome.runs_done_now, outcome.runs_done_before, outcome.wall_seconds,
               where.empty() ? fmt::format("{} threads", threads) : where);
    try {
        const Analysis analysis = analyze(results::read_results(directory));
        fmt::print("\n{}", summary_table(analysis, TableOptions{}));
    } catch (const std::exception& e) {
        // The runs are done and on disk; only the summary could not be made.
        fmt::print("\nno summary: {}\n", e.what());
    }
    fmt::print("\nresults: {}\nstatistics and the paper's tables: starling stats {}\n",
               directory.string(), directory.string());
}

int command_run(const std::vector<std::string>& args, const Registry& registry) {
    if (const auto ranks = mpi_job_size_from_environment()) {
#ifdef STARLING_HAVE_MPI
        return command_run_mpi(args, registry);
#else
        if (*ranks > 1)
            throw Error(
                "this starling was built without MPI, and under mpirun every rank would run "
                "the whole experiment: build it with Debian's libopenmpi-dev installed, or "
                "split the experiment with --shard I/N and starling merge (docs/cluster.md)");
#endif
    }
    const RunArguments a = read_run_arguments(args);
    if (a.help) {
        std::cout << a.usage;
        return a.asked_for_help ? 0 : 2;
    }
    const Experiment experiment = load_experiment(a.experiment, registry);
    if (a.check) {
        check_experiment(experiment, registry);
        fmt::print(
            "starling run --check: experiment '{}' is valid: {} runs ({} problems x {} "
            "algorithms x {})\n",
            experiment.name, expand_runs(experiment).size(), experiment.problems.size(),
            experiment.algorithms.size(), experiment.runs);
        return 0;
    }
    RunnerOptions runner = runner_options(a, experiment);
    const std::size_t total = expand_runs(experiment).size();
    fmt::print(
        "starling run: experiment '{}', {} runs ({} problems x {} algorithms x {}){}, "
        "results in {}\n",
        experiment.name, total, experiment.problems.size(), experiment.algorithms.size(),
        experiment.runs,
        a.shard ? fmt::format(", shard {}: {} of them", a.shard->describe(), a.shard->size(total))
                : "",
        runner.output_directory->string());
    std::fflush(stdout);

    catch_stop_signals();
    runner.interrupt = &stop_signal;
    const RunnerOutcome outcome = run_experiment_matrix(experiment, registry, runner);
    if (outcome.interrupted) {
        const int signal = outcome.interrupted;
        const std::size_t in_scope = a.shard ? a.shard->size(total) : total;
        std::cerr << fmt::format(
            "\nstarling run: stopped by {} after {} of {} runs ({} done now); they are kept in "
            "{}.\nContinue with: starling run {} --out {}{} --resume\n",
            signal == SIGINT    ? "SIGINT (Ctrl-C)"
            : signal == SIGTERM ? "SIGTERM"
                                : "a signal",
            outcome.runs_done_before + outcome.runs_done_now, in_scope, outcome.runs_done_now,
            runner.output_directory->string(), a.experiment.string(),
            runner.output_directory->string(),
            a.shard ? " --shard " + a.shard->describe() : std::string());
        return 128 + signal;
    }
    print_run_outcome(outcome, *runner.output_directory,
                      runner_threads(runner.threads, outcome.runs_done_now), "");
    return 0;
}

}  // namespace starling::cli
