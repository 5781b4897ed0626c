#include "starling/experiment/experiment.hpp"

#include "starling/core/run_settings.hpp"

#include "starling/core/error.hpp"
#include "starling/core/memory_limits.hpp"
#include "starling/core/random.hpp"
#include "starling/experiment/metric.hpp"
#include "starling/experiment/yaml_reading.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace starling {

namespace {

using yaml::check_keys;
using yaml::key_text;
using yaml::number;
using yaml::read_parameters;
using yaml::require_map;
using yaml::scalar;
using yaml::whole_number;

std::string component_name(const YAML::Node& node, const ConfigLocation& where) {
    if (node.IsScalar()) return node.Scalar();
    require_map(node, where);
    if (!node["name"]) throw ConfigError(where, "missing key 'name'");
    return scalar(node["name"], where.child("name"));
}

template <class Entry>
const Entry& find_component(const std::map<std::string, Entry>& entries, const std::string& name,
                            const std::string& kind, const ConfigLocation& where) {
    auto it = entries.find(name);
    if (it == entries.end()) {
        std::vector<std::string> names;
        for (const auto& [n, e] : entries)
            names.push_back(n);
        throw ConfigError(where, fmt::format("unknown {} '{}'; known {}s: {}", kind, name, kind,
                                             fmt::join(names, ", ")));
    }
    return it->second;
}

void ensure_unique_labels(const std::vector<std::string>& labels, const std::string& section,
                          const ConfigLocation& where) {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < labels.size(); ++i)
        if (!seen.insert(labels[i]).second)
            throw ConfigError(where.child(section).index(i),
                              fmt::format("label '{}' is used twice; give each entry its own "
                                          "'label'",
                                          labels[i]));
}

StatisticsSettings parse_statistics(const YAML::Node& node, const ConfigLocation& where,
                                    const std::vector<AlgorithmSetup>& algorithms) {
    StatisticsSettings s;
    s.reference = algorithms.front().label;
    if (!node) return s;
    require_map(node, where);
    check_keys(node, {"reference", "alpha", "metric", "zero_below"}, where);
    if (node["reference"]) {
        const auto w = where.child("reference");
        s.reference = scalar(node["reference"], w);
        const bool known =
            std::any_of(algorithms.begin(), algorithms.end(),
                        [&](const AlgorithmSetup& a) { return a.label == s.reference; });
        if (!known) {
            std::vector<std::string> names;
            for (const auto& a : algorithms)
                names.push_back(a.label);
            throw ConfigError(w, fmt::format("no algorithm is labelled '{}'; expected one of: {}",
                                             s.reference, fmt::join(names, ", ")));
        }
    }
    if (node["alpha"]) {
        const auto w = where.child("alpha");
        s.alpha = number<double>(node["alpha"], w, "a real in (0, 1)");
        if (!(s.alpha > 0 && s.alpha < 1))
            throw ConfigError(w, fmt::format("expected a real in (0, 1), got {}", s.alpha));
    }
    if (node["metric"]) {
        const auto w = where.child("metric");
        s.metric = scalar(node["metric"], w);
        if (!Metric::parse(s.metric))
            throw ConfigError(w, fmt::format("expected {}, got '{}'", metric_choices, s.metric));
    }
    if (node["zero_below"]) {
        const auto w = where.child("zero_below");
        s.zero_below = number<double>(node["zero_below"], w, "a real >= 0");
        if (!(*s.zero_below >= 0))
            throw ConfigError(w, fmt::format("expected a real >= 0, got {}", *s.zero_below));
    }
    return s;
}

}  // namespace

Termination parse_termination(const YAML::Node& node, const ConfigLocation& where) {
    require_map(node, where);
    check_keys(node, {"evaluations", "iterations", "target", "seconds"}, where);
    Termination t;
    auto positive_count = [&](const char* key) {
        const auto w = where.child(key);
        const double v = number<double>(node[key], w, "a whole number");
        // Up to 2^53, where a double still holds every whole number (and far beyond any run);
        // checked before the conversion, which is undefined for a value out of its range
        // (found by fuzzing: fuzz/regressions/experiment_reader/huge-evaluations.yaml).
        constexpr double largest = 9007199254740992.0;
        if (!(v >= 1 && v <= largest) || v != std::floor(v))
            throw ConfigError(
                w, fmt::format("expected a whole number >= 1 (at most 2^53), got {}", v));
        return std::uint64_t(v);
    };
    if (node["evaluations"]) t.evaluations = positive_count("evaluations");
    if (node["iterations"]) t.iterations = positive_count("iterations");
    if (node["target"]) t.target = number<double>(node["target"], where.child("target"), "a real");
    if (node["seconds"]) {
        t.seconds = number<double>(node["seconds"], where.child("seconds"), "a real");
        if (!(*t.seconds > 0)) throw ConfigError(where.child("seconds"), "expected seconds > 0");
    }
    if (!t.any())
        throw ConfigError(where, "give at least one of evaluations, iterations, target, seconds");
    return t;
}

std::vector<std::string> read_experiment_plugins(const std::filesystem::path& file) {
    const YAML::Node root = yaml::load_file(file);
    std::vector<std::string> plugins;
    if (root.IsMap() && root["plugins"]) {
        const ConfigLocation where{file.string(), "plugins"};
        if (!root["plugins"].IsSequence()) throw ConfigError(where, "expected a list of paths");
        const auto base = file.parent_path();
        for (std::size_t i = 0; i < root["plugins"].size(); ++i) {
            std::filesystem::path p = scalar(root["plugins"][i], where.index(i));
            plugins.push_back((p.is_absolute() ? p : base / p).lexically_normal().string());
        }
    }
    return plugins;
}

Experiment load_experiment(const std::filesystem::path& file, const Registry& registry) {
    return parse_experiment(yaml::load_file(file), file, registry);
}

namespace {

// One entry of `problems:`: its registered name, label, termination and parameters.
ProblemSetup parse_problem_setup(const YAML::Node& node, const ConfigLocation& where,
                                 const Registry& registry) {
    ProblemSetup setup;
    setup.name = component_name(node, where);
    const ProblemEntry& entry =
        find_component(registry.problems(), setup.name, "problem", where.child("name"));
    std::map<std::string, ParameterValue> given;
    if (node.IsMap()) {
        given = read_parameters(node, entry.info, {"name", "label", "termination"}, where);
        if (node["label"]) setup.label = scalar(node["label"], where.child("label"));
        if (node["termination"])
            setup.termination = parse_termination(node["termination"], where.child("termination"));
    }
    setup.parameters = resolve_parameters(entry.info, given, where);
    if (setup.label.empty())
        setup.label = entry.default_label ? entry.default_label(setup.parameters) : setup.name;
    return setup;
}

// The run settings given for the whole experiment (constraints, penalty_weight,
// initialization): they apply to every algorithm whose entry does not set them.
std::map<std::string, ParameterValue> experiment_run_settings(const YAML::Node& root,
                                                              const ConfigLocation& top) {
    const ComponentInfo run_info{"the experiment", "", run_parameters(RunDefaults{})};
    std::map<std::string, ParameterValue> settings;
    for (const std::string& key : run_parameter_names())
        if (root[key])
            settings[key] = parameter_from_yaml(*run_info.find(key), root[key], top.child(key));
    return settings;
}

// One entry of `algorithms:`: its registered name, label, termination (the experiment's unless
// it has its own), parameters (with the experiment's run settings where it sets none), and its
// encoding (the name's default unless it chooses one) with the encoding's parameters.
AlgorithmSetup parse_algorithm_setup(const YAML::Node& node, const ConfigLocation& where,
                                     const Registry& registry,
                                     const Termination& experiment_termination,
                                     const std::map<std::string, ParameterValue>& run_settings) {
    AlgorithmSetup setup;
    setup.name = component_name(node, where);
    const AlgorithmEntry& entry =
        find_component(registry.algorithms(), setup.name, "algorithm", where.child("name"));
    std::map<std::string, ParameterValue> given;
    setup.encoding = entry.default_encoding;
    std::map<std::string, ParameterValue> encoding_given;
    const EncodingEntry* encoding_entry = nullptr;
    setup.termination = experiment_termination;
    if (node.IsMap()) {
        given =
            read_parameters(node, entry.info, {"name", "label", "encoding", "termination"}, where);
        if (node["label"]) setup.label = scalar(node["label"], where.child("label"));
        if (node["termination"]) {
            setup.termination = parse_termination(node["termination"], where.child("termination"));
            setup.own_termination = true;
        }
        if (node["encoding"]) {
            const auto ew = where.child("encoding");
            setup.encoding = component_name(node["encoding"], ew);
            encoding_entry = &find_component(registry.encodings(), setup.encoding, "encoding",
                                             node["encoding"].IsMap() ? ew.child("name") : ew);
            if (node["encoding"].IsMap())
                encoding_given =
                    read_parameters(node["encoding"], encoding_entry->info, {"name"}, ew);
        }
    }
    if (!encoding_entry)
        encoding_entry = &find_component(registry.encodings(), setup.encoding, "encoding",
                                         where.child("encoding"));
    for (const auto& [key, value] : run_settings)
        given.emplace(key, value);
    setup.parameters = resolve_parameters(entry.info, given, where);
    setup.encoding_parameters =
        resolve_parameters(encoding_entry->info, encoding_given, where.child("encoding"));
    if (setup.label.empty()) setup.label = setup.name;
    return setup;
}

// A non-empty YAML list under `key`, or the error that names it.
YAML::Node non_empty_list(const YAML::Node& root, const std::string& key, const std::string& what,
                          const ConfigLocation& at) {
    if (!root[key] || !root[key].IsSequence() || root[key].size() == 0)
        throw ConfigError(at, "expected a non-empty list of " + what);
    return root[key];
}

}  // namespace

Experiment parse_experiment(const YAML::Node& root, const std::filesystem::path& file,
                            const Registry& registry) {
    const ConfigLocation top{file.string(), ""};
    require_map(root, top);
    check_keys(
        root,
        {"name", "description", "seed", "runs", "termination", "problems", "algorithms", "plugins",
         "trace_every", "statistics", "constraints", "penalty_weight", "initialization"},
        top);
    Experiment e;
    e.file = file;
    e.name = root["name"] ? scalar(root["name"], top.child("name")) : file.stem().string();
    if (root["description"]) e.description = scalar(root["description"], top.child("description"));
    if (root["seed"]) e.seed = whole_number(root["seed"], top.child("seed"), 0);
    if (root["runs"]) e.runs = std::size_t(whole_number(root["runs"], top.child("runs"), 1));
    if (root["trace_every"])
        e.trace_every = std::size_t(whole_number(root["trace_every"], top.child("trace_every"), 1));
    e.termination = root["termination"]
                        ? parse_termination(root["termination"], top.child("termination"))
                        : Termination{std::nullopt, 200, std::nullopt, std::nullopt};
    if (root["plugins"]) e.plugins = read_experiment_plugins(file);

    const auto problems_at = top.child("problems");
    const YAML::Node problems = non_empty_list(root, "problems", "problems", problems_at);
    std::vector<std::string> labels;
    for (std::size_t i = 0; i < problems.size(); ++i) {
        e.problems.push_back(parse_problem_setup(problems[i], problems_at.index(i), registry));
        labels.push_back(e.problems.back().label);
    }
    ensure_unique_labels(labels, "problems", top);

    const auto algorithms_at = top.child("algorithms");
    const YAML::Node algorithms = non_empty_list(root, "algorithms", "algorithms", algorithms_at);
    labels.clear();
    const auto run_settings = experiment_run_settings(root, top);
    for (std::size_t i = 0; i < algorithms.size(); ++i) {
        e.algorithms.push_back(parse_algorithm_setup(algorithms[i], algorithms_at.index(i),
                                                     registry, e.termination, run_settings));
        labels.push_back(e.algorithms.back().label);
    }
    ensure_unique_labels(labels, "algorithms", top);
    // The run matrix is expanded in memory (and each run is a line of runs.jsonl).
    const double matrix = double(e.runs) * double(e.problems.size()) * double(e.algorithms.size());
    if (matrix > double(max_experiment_runs))
        throw ConfigError(top.child("runs"),
                          fmt::format("runs: {} x {} problems x {} algorithms is {:.4g} runs; an "
                                      "experiment holds at most {} (split it into several)",
                                      e.runs, e.problems.size(), e.algorithms.size(), matrix,
                                      max_experiment_runs));
    e.statistics = parse_statistics(root["statistics"], top.child("statistics"), e.algorithms);
    return e;
}

Termination run_termination(const Experiment& experiment, const RunSpec& run) {
    const AlgorithmSetup& algorithm = experiment.algorithms.at(run.algorithm);
    if (algorithm.own_termination) return algorithm.termination;
    const ProblemSetup& problem = experiment.problems.at(run.problem);
    if (problem.termination) return *problem.termination;
    return experiment.termination;
}

std::vector<RunSpec> expand_runs(const Experiment& experiment) {
    std::vector<RunSpec> runs;
    std::size_t index = 0;
    for (std::size_t p = 0; p < experiment.problems.size(); ++p)
        for (std::size_t a = 0; a < experiment.algorithms.size(); ++a)
            for (std::size_t r = 0; r < experiment.runs; ++r)
                runs.push_back({index++, p, a, r,
                                derive_seed(experiment.seed, experiment.problems[p].label,
                                            experiment.algorithms[a].label, r)});
    return runs;
}

ProblemContext problem_context(const Experiment& experiment) {
    ProblemContext c;
    c.base_directory =
        experiment.file.empty() ? std::filesystem::path(".") : experiment.file.parent_path();
    if (c.base_directory.empty()) c.base_directory = ".";
    return c;
}

AnyProblem make_problem(const Registry& registry, const ProblemSetup& setup,
                        const ProblemContext& context) {
    ProblemContext with_registry = context;
    if (!with_registry.registry) with_registry.registry = &registry;
    return registry.problem(setup.name).make(setup.parameters, with_registry);
}

AnyOptimizer make_optimizer(const Registry& registry, const AlgorithmSetup& setup) {
    return registry.algorithm(setup.name).make(setup.parameters, registry);
}

nlohmann::json to_json(const Termination& t) {
    nlohmann::json j = nlohmann::json::object();
    if (t.evaluations) j["evaluations"] = *t.evaluations;
    if (t.iterations) j["iterations"] = *t.iterations;
    if (t.target) j["target"] = *t.target;
    if (t.seconds) j["seconds"] = *t.seconds;
    return j;
}

nlohmann::json to_json(const Experiment& e) {
    nlohmann::json problems = nlohmann::json::array();
    for (const auto& p : e.problems)
        problems.push_back(
            {{"label", p.label},
             {"name", p.name},
             {"parameters", to_json(p.parameters)},
             {"termination", p.termination ? to_json(*p.termination) : nlohmann::json(nullptr)}});
    nlohmann::json algorithms = nlohmann::json::array();
    for (const auto& a : e.algorithms)
        algorithms.push_back(
            {{"label", a.label},
             {"name", a.name},
             {"parameters", to_json(a.parameters)},
             {"encoding", {{"name", a.encoding}, {"parameters", to_json(a.encoding_parameters)}}},
             {"termination", to_json(a.termination)},
             {"own_termination", a.own_termination}});
    nlohmann::json statistics{
        {"reference", e.statistics.reference},
        {"alpha", e.statistics.alpha},
        {"metric", e.statistics.metric},
        {"zero_below", e.statistics.zero_below ? nlohmann::json(*e.statistics.zero_below)
                                               : nlohmann::json(nullptr)}};
    // Paths absolute, so that the same experiment reads the same from any working directory.
    auto absolute = [](const std::filesystem::path& p) {
        return p.empty() ? std::string() : std::filesystem::absolute(p).lexically_normal().string();
    };
    std::vector<std::string> plugins;
    for (const auto& p : e.plugins)
        plugins.push_back(absolute(p));
    return {{"name", e.name},
            {"description", e.description},
            {"file", absolute(e.file)},
            {"seed", e.seed},
            {"runs", e.runs},
            {"termination", to_json(e.termination)},
            {"trace_every", e.trace_every},
            {"statistics", statistics},
            {"plugins", plugins},
            {"problems", problems},
            {"algorithms", algorithms}};
}

}  // namespace starling
