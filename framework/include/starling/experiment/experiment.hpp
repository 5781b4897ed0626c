#pragma once
// An experiment: problems x algorithms x runs, read from YAML and resolved against the
// registry (every name checked, every parameter validated and its default filled in).
// docs/experiments.md describes the format.

#include "starling/core/registry.hpp"
#include "starling/core/termination.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace starling {

struct ProblemSetup {
    std::string label;  // unique in the experiment; part of every run's seed
    std::string name;   // registered problem name
    ParameterSet parameters;
    // The problem's own termination (e.g. a budget of 10000 x dimension), when it has one.
    std::optional<Termination> termination;
};

struct AlgorithmSetup {
    std::string label;  // unique in the experiment; part of every run's seed
    std::string name;   // registered algorithm name
    ParameterSet parameters;
    std::string encoding;  // registered encoding name (the algorithm's default unless chosen)
    ParameterSet encoding_parameters;
    Termination termination;       // the experiment's, or the algorithm's own override
    bool own_termination = false;  // true when the algorithm's entry sets its termination
};

// How `starling stats` reads the results unless its options say otherwise.
struct StatisticsSettings {
    std::string reference;           // algorithm label; the first algorithm unless chosen
    double alpha = 0.05;             // significance level of every test
    std::string metric = "fitness";  // "fitness", "error" (fitness - known optimum), "term:<name>"
    std::optional<double> zero_below;  // values below this count as 0 (CEC: 1e-8 on errors)
};

struct Experiment {
    std::filesystem::path file;  // where it was read from (empty when built in code)
    std::string name;
    std::string description;
    std::uint64_t seed = 1;
    std::size_t runs = 1;
    Termination termination;
    std::vector<std::string> plugins;  // plugin paths, resolved against the file's folder
    std::vector<ProblemSetup> problems;
    std::vector<AlgorithmSetup> algorithms;
    std::size_t trace_every = 1;  // keep every k-th iteration of the trace (and the last)
    StatisticsSettings statistics;
};

// One cell of the run matrix.
struct RunSpec {
    std::size_t index = 0;  // position in the matrix: problem-major, then algorithm, then run
    std::size_t problem = 0;
    std::size_t algorithm = 0;
    std::size_t run = 0;
    std::uint64_t seed = 0;
};

// The plugin list of an experiment file, without resolving anything else (plugins must be
// loaded before the rest can be checked against the registry).
std::vector<std::string> read_experiment_plugins(const std::filesystem::path& file);

Experiment load_experiment(const std::filesystem::path& file, const Registry& registry);
Experiment parse_experiment(const YAML::Node& root, const std::filesystem::path& file,
                            const Registry& registry);

std::vector<RunSpec> expand_runs(const Experiment& experiment);

// The termination of one run: the algorithm's own if its entry sets one, else the problem's if
// its entry sets one, else the experiment's. The most specific block replaces the others whole.
Termination run_termination(const Experiment& experiment, const RunSpec& run);

// The context a problem of this experiment is built in (relative paths resolve against the
// experiment file's folder).
ProblemContext problem_context(const Experiment& experiment);
AnyProblem make_problem(const Registry& registry, const ProblemSetup& setup,
                        const ProblemContext& context);
AnyOptimizer make_optimizer(const Registry& registry, const AlgorithmSetup& setup);

// Reads termination keys (evaluations, iterations, target, seconds) from a YAML map.
Termination parse_termination(const YAML::Node& node, const ConfigLocation& where);
nlohmann::json to_json(const Termination& termination);
// The experiment as resolved: every default filled in (for manifests).
nlohmann::json to_json(const Experiment& experiment);

}  // namespace starling
