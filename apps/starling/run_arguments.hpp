#pragma once
// The options of `starling run`, read once and shared by the one-machine run (command_run.cpp)
// and the run under mpirun (command_run_mpi.cpp).

#include "starling/experiment/runner.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace starling::cli {

struct RunArguments {
    bool help = false;            // --help, or no experiment: print usage
    bool asked_for_help = false;  // --help itself (exit 0 rather than 2)
    std::string usage;            // the text to print then
    std::filesystem::path experiment;
    std::optional<std::filesystem::path> out;
    std::size_t threads = 0;
    bool resume = false;
    bool check = false;
    bool quiet = false;
    std::optional<Shard> shard;
};

// Reads the arguments of `starling run`; throws boost::program_options errors for bad syntax
// and starling::Error for a bad --shard value.
RunArguments read_run_arguments(const std::vector<std::string>& args);

// The runner options for these arguments (the results directory resolved).
RunnerOptions runner_options(const RunArguments& arguments, const Experiment& experiment);

// What `starling run` prints at the end: the counts, the summary table, where the results are.
void print_run_outcome(const RunnerOutcome& outcome, const std::filesystem::path& directory,
                       std::size_t threads, const std::string& where);

}  // namespace starling::cli
