#pragma once
// Runs an experiment's matrix and collects one record per run.

#include "starling/experiment.hpp"
#include "starling/solve.hpp"

#include <filesystem>
#include <functional>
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
    std::optional<std::filesystem::path> output_directory;
    std::ostream* log = nullptr;  // one line per finished run, when set
};

std::vector<RunRecord> run_experiment(const Experiment& experiment, const Registry& registry,
                                      const RunnerOptions& options);

// Per problem x algorithm: mean, std, median, min, max of the best fitness; printed as a table.
void print_summary(std::ostream& out, const Experiment& experiment,
                   const std::vector<RunRecord>& records);

}  // namespace starling
