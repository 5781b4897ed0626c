#include "starling/experiment.hpp"

#include "starling/error.hpp"
#include "starling/random.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <set>

namespace starling {

namespace {

YAML::Node load_yaml_file(const std::filesystem::path& file) {
    if (!std::filesystem::exists(file))
        throw ConfigError({file.string(), ""}, "file not found");
    try {
        return YAML::LoadFile(file.string());
    } catch (const YAML::Exception& e) {
        throw ConfigError({file.string(), ""},
                          fmt::format("not valid YAML (line {}, column {}): {}", e.mark.line + 1,
                                      e.mark.column + 1, e.msg));
    }
}

void require_map(const YAML::Node& node, const ConfigLocation& where) {
    if (!node.IsMap()) throw ConfigError(where, "expected a mapping of keys to values");
}

void check_keys(const YAML::Node& node, const std::set<std::string>& allowed,
                const ConfigLocation& where) {
    for (const auto& kv : node) {
        const std::string key = kv.first.as<std::string>();
        if (!allowed.count(key))
            throw ConfigError(where.child(key),
                              fmt::format("unknown key; expected one of: {}", fmt::join(allowed, ", ")));
    }
}

std::string scalar(const YAML::Node& node, const ConfigLocation& where) {
    if (!node.IsScalar()) throw ConfigError(where, "expected a single value");
    return node.Scalar();
}

template <class T>
T number(const YAML::Node& node, const ConfigLocation& where, const char* expected) {
    const std::string text = scalar(node, where);
    try {
        return node.as<T>();
    } catch (const YAML::Exception&) {
        throw ConfigError(where, fmt::format("cannot read '{}' as {}", text, expected));
    }
}

// Splits a component's YAML map into its reserved keys and its parameters, converting each
// parameter to the type its spec asks for.
std::map<std::string, ParameterValue> read_parameters(const YAML::Node& node,
                                                      const ComponentInfo& info,
                                                      const std::set<std::string>& reserved,
                                                      const ConfigLocation& where) {
    std::map<std::string, ParameterValue> given;
    for (const auto& kv : node) {
        const std::string key = kv.first.as<std::string>();
        if (reserved.count(key)) continue;
        const ParameterSpec* spec = info.find(key);
        if (!spec) {
            std::vector<std::string> names(reserved.begin(), reserved.end());
            for (const auto& p : info.parameters) names.push_back(p.name);
            throw ConfigError(where.child(key),
                              fmt::format("'{}' has no parameter '{}'; expected one of: {}",
                                          info.name, key, fmt::join(names, ", ")));
        }
        given[key] = parameter_from_yaml(*spec, kv.second, where.child(key));
    }
    return given;
}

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
        for (const auto& [n, e] : entries) names.push_back(n);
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

}  // namespace

Termination parse_termination(const YAML::Node& node, const ConfigLocation& where) {
    require_map(node, where);
    check_keys(node, {"evaluations", "iterations", "target", "seconds"}, where);
    Termination t;
    auto positive_count = [&](const char* key) {
        const auto w = where.child(key);
        const double v = number<double>(node[key], w, "a whole number");
        if (v < 1 || v != double(std::uint64_t(v)))
            throw ConfigError(w, fmt::format("expected a whole number >= 1, got {}", v));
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
    const YAML::Node root = load_yaml_file(file);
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
    return parse_experiment(load_yaml_file(file), file, registry);
}

Experiment parse_experiment(const YAML::Node& root, const std::filesystem::path& file,
                            const Registry& registry) {
    const ConfigLocation top{file.string(), ""};
    require_map(root, top);
    check_keys(root,
               {"name", "description", "seed", "runs", "termination", "problems", "algorithms",
                "plugins"},
               top);
    Experiment e;
    e.file = file;
    e.name = root["name"] ? scalar(root["name"], top.child("name")) : file.stem().string();
    if (root["seed"]) {
        const auto w = top.child("seed");
        const double s = number<double>(root["seed"], w, "a whole number >= 0");
        if (s < 0 || s != double(std::uint64_t(s)))
            throw ConfigError(w, "expected a whole number >= 0");
        e.seed = root["seed"].as<std::uint64_t>();
    }
    if (root["runs"]) {
        const auto w = top.child("runs");
        const double r = number<double>(root["runs"], w, "a whole number >= 1");
        if (r < 1 || r != double(std::size_t(r)))
            throw ConfigError(w, "expected a whole number >= 1");
        e.runs = std::size_t(r);
    }
    e.termination = root["termination"]
                        ? parse_termination(root["termination"], top.child("termination"))
                        : Termination{std::nullopt, 200, std::nullopt, std::nullopt};
    if (root["plugins"]) e.plugins = read_experiment_plugins(file);

    const auto problems_at = top.child("problems");
    if (!root["problems"] || !root["problems"].IsSequence() || root["problems"].size() == 0)
        throw ConfigError(problems_at, "expected a non-empty list of problems");
    std::vector<std::string> labels;
    for (std::size_t i = 0; i < root["problems"].size(); ++i) {
        const YAML::Node node = root["problems"][i];
        const auto where = problems_at.index(i);
        ProblemSetup setup;
        setup.name = component_name(node, where);
        const ProblemEntry& entry =
            find_component(registry.problems(), setup.name, "problem", where.child("name"));
        std::map<std::string, ParameterValue> given;
        if (node.IsMap()) {
            given = read_parameters(node, entry.info, {"name", "label"}, where);
            if (node["label"]) setup.label = scalar(node["label"], where.child("label"));
        }
        setup.parameters = resolve_parameters(entry.info, given, where);
        if (setup.label.empty())
            setup.label = entry.default_label ? entry.default_label(setup.parameters) : setup.name;
        labels.push_back(setup.label);
        e.problems.push_back(std::move(setup));
    }
    ensure_unique_labels(labels, "problems", top);

    const auto algorithms_at = top.child("algorithms");
    if (!root["algorithms"] || !root["algorithms"].IsSequence() || root["algorithms"].size() == 0)
        throw ConfigError(algorithms_at, "expected a non-empty list of algorithms");
    labels.clear();
    for (std::size_t i = 0; i < root["algorithms"].size(); ++i) {
        const YAML::Node node = root["algorithms"][i];
        const auto where = algorithms_at.index(i);
        AlgorithmSetup setup;
        setup.name = component_name(node, where);
        const AlgorithmEntry& entry =
            find_component(registry.algorithms(), setup.name, "algorithm", where.child("name"));
        std::map<std::string, ParameterValue> given;
        setup.encoding = entry.default_encoding;
        std::map<std::string, ParameterValue> encoding_given;
        const EncodingEntry* encoding_entry = nullptr;
        setup.termination = e.termination;
        if (node.IsMap()) {
            given = read_parameters(node, entry.info, {"name", "label", "encoding", "termination"},
                                    where);
            if (node["label"]) setup.label = scalar(node["label"], where.child("label"));
            if (node["termination"])
                setup.termination =
                    parse_termination(node["termination"], where.child("termination"));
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
        setup.parameters = resolve_parameters(entry.info, given, where);
        setup.encoding_parameters =
            resolve_parameters(encoding_entry->info, encoding_given, where.child("encoding"));
        if (setup.label.empty()) setup.label = setup.name;
        labels.push_back(setup.label);
        e.algorithms.push_back(std::move(setup));
    }
    ensure_unique_labels(labels, "algorithms", top);
    return e;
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
    c.base_directory = experiment.file.empty() ? std::filesystem::path(".")
                                               : experiment.file.parent_path();
    if (c.base_directory.empty()) c.base_directory = ".";
    return c;
}

AnyProblem make_problem(const Registry& registry, const ProblemSetup& setup,
                        const ProblemContext& context) {
    return registry.problem(setup.name).make(setup.parameters, context);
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
        problems.push_back({{"label", p.label}, {"name", p.name}, {"parameters", to_json(p.parameters)}});
    nlohmann::json algorithms = nlohmann::json::array();
    for (const auto& a : e.algorithms)
        algorithms.push_back({{"label", a.label},
                              {"name", a.name},
                              {"parameters", to_json(a.parameters)},
                              {"encoding", {{"name", a.encoding},
                                            {"parameters", to_json(a.encoding_parameters)}}},
                              {"termination", to_json(a.termination)}});
    return {{"name", e.name},         {"file", e.file.string()},
            {"seed", e.seed},         {"runs", e.runs},
            {"termination", to_json(e.termination)},
            {"plugins", e.plugins},   {"problems", problems},
            {"algorithms", algorithms}};
}

}  // namespace starling
