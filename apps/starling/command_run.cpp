#include "commands.hpp"

#include "starling/analysis.hpp"
#include "starling/runner.hpp"
#include "starling/tables.hpp"

#include <fmt/format.h>
#include <boost/program_options.hpp>

#include <unistd.h>

#include <iostream>

namespace po = boost::program_options;

namespace starling::cli {

int command_run(const std::vector<std::string>& args, const Registry& registry) {
    po::options_description options(
        "starling run EXPERIMENT.yaml [--out DIR] [--threads N] [--resume] [--shard I/N] [--check]");
    options.add_options()("help,h", "show this help")(
        "out,o", po::value<std::string>(),
        "the results directory (default: results/<name>-<date>-<time>)")(
        "threads,j", po::value<std::size_t>()->default_value(0),
        "worker threads; 0: one per hardware thread")(
        "resume",
        "continue the results directory given by --out: keep its finished runs, do "
        "the rest")("shard", po::value<std::string>(),
                   "run only the I-th of N disjoint, balanced parts of the run matrix (a job "
                   "array); join the parts with starling merge")("check",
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
    std::optional<Shard> shard;
    if (vm.count("shard")) {
        shard = parse_shard(vm["shard"].as<std::string>());
        if (!vm.count("out"))
            throw Error("--shard needs --out DIR: each shard writes its own results directory");
    }

    RunnerOptions runner;
    runner.output_directory = vm.count("out") ? std::filesystem::path(vm["out"].as<std::string>())
                                              : default_output_directory(experiment);
    runner.threads = vm["threads"].as<std::size_t>();
    runner.resume = vm.count("resume") > 0;
    runner.shard = shard;
    runner.keep_records = false;  // everything is in runs.jsonl
    runner.log = &std::cerr;
    runner.progress = vm.count("quiet")            ? ProgressStyle::none
                      : isatty(STDERR_FILENO) == 1 ? ProgressStyle::bar
                                                   : ProgressStyle::lines;
    const std::size_t total = expand_runs(experiment).size();
    fmt::print(
        "starling run: experiment '{}', {} runs ({} problems x {} algorithms x {}){}, "
        "results in {}\n",
        experiment.name, total, experiment.problems.size(), experiment.algorithms.size(),
        experiment.runs,
        shard ? fmt::format(", shard {}: {} of them", shard->describe(), shard->size(total)) : "",
        runner.output_directory->string());
    std::fflush(stdout);

    const RunnerOutcome outcome = run_experiment_matrix(experiment, registry, runner);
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
