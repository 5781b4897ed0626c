// `starling run` as one rank of an MPI job (mpirun -n K starling run X.yaml --out DIR). Every
// rank reads the arguments and the experiment; errors are agreed on, so that every rank stops
// and rank 0 alone prints them, once. Built only when MPI is found.

#include "commands.hpp"
#include "run_arguments.hpp"
#include "stop_signals.hpp"

#include "starling/core/error.hpp"
#include "starling/mpi_runner.hpp"
#include "starling/mpi_session.hpp"

#include <fmt/format.h>
#include <boost/program_options/errors.hpp>

#include <iostream>

namespace starling::cli {

// Long but linear, and kept in one place on purpose: every rank reads the arguments and the
// experiment, all agree on one error before any can stop alone (a rank that returned early
// would leave the others waiting in MPI), then the check, the banner and the run.
int command_run_mpi(const std::vector<std::string>& args, const Registry& registry) {
    const mpi::Session session;
    const bool root = session.rank() == 0;
    const auto stop = [&](const std::string& error, int code) {
        if (root) std::cerr << "starling run: " << error << "\n";
        return code;
    };

    RunArguments a;
    std::optional<Experiment> experiment;
    std::string error;
    int code = 1;
    try {
        a = read_run_arguments(args);
        if (!a.help) {
            if (a.shard)
                throw Error(fmt::format(
                    "--shard {} cannot be used under mpirun: MPI hands the runs out to the "
                    "ranks itself; use mpirun, or --shard in separate jobs, not both",
                    a.shard->describe()));
            if (!a.check && !a.out)
                throw Error(
                    "under mpirun give --out DIR: every rank must agree on the results "
                    "directory");
            experiment = load_experiment(a.experiment, registry);
            if (a.check) check_experiment(*experiment, registry);
        }
    } catch (const boost::program_options::error& e) {
        error = std::string(e.what()) + " (see starling run --help)";
        code = 2;
    } catch (const std::exception& e) {
        error = e.what();
    }
    if (const auto agreed = session.agree(error); !agreed.empty()) return stop(agreed, code);
    if (a.help) {
        if (root) std::cout << a.usage;
        return a.asked_for_help ? 0 : 2;
    }
    if (a.check) {
        if (root)
            fmt::print(
                "starling run --check: experiment '{}' is valid on {} ranks: {} runs ({} "
                "problems x {} algorithms x {})\n",
                experiment->name, session.size(), expand_runs(*experiment).size(),
                experiment->problems.size(), experiment->algorithms.size(), experiment->runs);
        return 0;
    }

    RunnerOptions runner = runner_options(a, *experiment);
    if (!root) {
        runner.log = &std::cerr;  // only for what stops the job; no progress from the others
        runner.progress = ProgressStyle::none;
    }
    const std::size_t threads = runner_threads(runner.threads, expand_runs(*experiment).size());
    if (root) {
        fmt::print(
            "starling run: experiment '{}', {} runs ({} problems x {} algorithms x {}) on {} "
            "MPI ranks x {} threads, results in {}\n",
            experiment->name, expand_runs(*experiment).size(), experiment->problems.size(),
            experiment->algorithms.size(), experiment->runs, session.size(), threads,
            runner.output_directory->string());
        std::fflush(stdout);
    }
    if (root) {
        // Rank 0 writes the results; it stops between two lines (the other ranks hold nothing
        // and keep the signals' default: they end at once).
        catch_stop_signals();
        runner.interrupt = &stop_signal;
    }
    try {
        const RunnerOutcome outcome = mpi::run_experiment(*experiment, registry, runner, session);
        if (root)
            print_run_outcome(outcome, *runner.output_directory, threads,
                              fmt::format("{} MPI ranks x {} threads", session.size(), threads));
    } catch (const std::exception& e) {
        return stop(e.what(), 1);
    }
    return 0;
}

}  // namespace starling::cli
