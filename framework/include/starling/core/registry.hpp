#pragma once
// The registry: every algorithm, problem and encoding is found here by name. Built-in
// components and third-party plugins register the same way, through a function
//   void register_components(starling::Registry&)
// so nothing in framework/ names any of them.

#include "starling/core/encoding.hpp"
#include "starling/core/optimizer.hpp"
#include "starling/core/parameters.hpp"
#include "starling/core/problem.hpp"
#include "starling/core/run_settings.hpp"
#include "starling/core/variation.hpp"

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace starling {

class Registry;

// What a problem factory may need beyond its parameters: the folder relative paths in the
// configuration (a scenario file, a DEM) are resolved against, and the registry the problem was
// found in, for the components it is built from (the UAV problem's cost terms); null when the
// problem is built outside one.
struct ProblemContext {
    std::filesystem::path base_directory = ".";
    const Registry* registry = nullptr;
};

struct AlgorithmEntry {
    ComponentInfo info;
    // The encoding this name pairs the optimizer with unless the user chooses another:
    // "spso" is PSO with "spherical-chain", "theta-pso" PSO with "phase-angle".
    std::string default_encoding = "cartesian";
    std::string reference;  // the paper or book the implementation follows
    // The registry is passed so an optimizer can look up named operators (see variation.hpp).
    std::function<AnyOptimizer(const ParameterSet&, const class Registry&)> make;
    std::string origin;  // set by the registry: "built-in" or the plugin file
    // The defaults of the run's own settings for this name (constraint rule, initialization);
    // the registry adds them to info.parameters (run_settings.hpp).
    RunDefaults run_defaults{};
};

struct ProblemEntry {
    ComponentInfo info;
    std::function<AnyProblem(const ParameterSet&, const ProblemContext&)> make;
    // How runs of this problem are labelled when the user gives no label (e.g. the scenario's
    // file name); empty means the registered name.
    std::function<std::string(const ParameterSet&)> default_label;
    std::string origin;
};

struct EncodingEntry {
    ComponentInfo info;
    std::function<AnyEncoding(const ParameterSet&, const EncodingContext&)> make;
    std::string origin;
};

struct OperatorEntry {
    ComponentInfo info;
    std::function<std::shared_ptr<const VariationOperator>(const ParameterSet&)> make;
    std::string origin;
};

// A component of a kind that the framework does not know: a plugin defines the kind (the
// path-planning plugin's "cost-term") and what its entries hold; the registry stores, lists and
// finds them, with their origin, like the other components. `value` is the kind's own entry type,
// type-erased: the kind's owner wrote it and is the one that casts it back, so the kind's name
// stands for the type.
struct ExtensionEntry {
    std::string kind;
    ComponentInfo info;
    std::shared_ptr<const void> value;
    std::string origin;
};

// A subcommand of `starling` that a plugin adds (the path-planning plugin adds `plan` and
// `evaluate`). args are the words after the command's name.
struct CommandEntry {
    std::string name;
    std::string summary;
    std::function<int(const std::vector<std::string>& args, const class Registry& registry)> run;
    std::string origin;
};

class Registry {
  public:
    // Adding a name that is already registered throws starling::Error naming both origins.
    void add(AlgorithmEntry entry);
    void add(ProblemEntry entry);
    void add(EncodingEntry entry);
    void add(OperatorEntry entry);
    void add(CommandEntry entry);
    void add(ExtensionEntry entry);

    // Lookups by name throw starling::Error listing the valid names.
    const AlgorithmEntry& algorithm(const std::string& name) const;
    const ProblemEntry& problem(const std::string& name) const;
    const EncodingEntry& encoding(const std::string& name) const;
    const AlgorithmEntry* find_algorithm(const std::string& name) const;
    const ProblemEntry* find_problem(const std::string& name) const;
    const EncodingEntry* find_encoding(const std::string& name) const;
    const OperatorEntry& variation_operator(const std::string& name) const;
    const CommandEntry* find_command(const std::string& name) const;
    // nullptr when no entry of that kind has that name.
    const ExtensionEntry* find_extension(const std::string& kind, const std::string& name) const;

    const std::map<std::string, AlgorithmEntry>& algorithms() const { return algorithms_; }
    const std::map<std::string, ProblemEntry>& problems() const { return problems_; }
    const std::map<std::string, EncodingEntry>& encodings() const { return encodings_; }
    const std::map<std::string, OperatorEntry>& operators() const { return operators_; }
    const std::map<std::string, CommandEntry>& commands() const { return commands_; }
    // Every entry of a kind, by name; and the kinds that have entries.
    std::vector<const ExtensionEntry*> extensions(const std::string& kind) const;
    std::vector<std::string> extension_kinds() const;

    // The plugin files whose components this registry holds.
    bool has_plugin(const std::string& file) const { return plugins_.count(file) != 0; }
    const std::set<std::string>& plugins() const { return plugins_; }
    // Adds what `add` registers as the plugin `file` (each entry's origin is the file), all or
    // nothing: `add` works on a copy, which replaces this registry only when it returns, so a
    // name that collides half-way leaves the registry as it was. Any exception comes back as a
    // starling::Error that starts "plugin FILE: ". The plugin loader and plugin manifests use it.
    void add_plugin(const std::string& file, const std::function<void(Registry&)>& add);

    // Where entries added from now on come from ("built-in", or a plugin's path).
    void set_origin(std::string origin) { origin_ = std::move(origin); }
    const std::string& origin() const { return origin_; }

  private:
    std::map<std::string, AlgorithmEntry> algorithms_;
    std::map<std::string, ProblemEntry> problems_;
    std::map<std::string, EncodingEntry> encodings_;
    std::map<std::string, OperatorEntry> operators_;
    std::map<std::string, CommandEntry> commands_;
    std::map<std::string, std::map<std::string, ExtensionEntry>> extensions_;  // kind, name
    std::set<std::string> plugins_;
    std::string origin_ = "built-in";
};

using RegisterFunction = void (*)(Registry&);

// What `starling list` lists, by kind: algorithms, problems, encodings, then each extension
// kind in the plural (cost-terms).
std::vector<std::string> listed_kinds(const Registry& registry);
// `starling list --json` (and the Python module's list()): each kind of `kinds` (every listed
// kind when empty) as an array of components with their parameters and origin.
nlohmann::json to_json(const Registry& registry, const std::vector<std::string>& kinds = {});

// Builds an encoding of the given name for a problem, with parameters already resolved.
AnyEncoding make_encoding(const Registry& registry, const std::string& name,
                          const ParameterSet& parameters, const AnyProblem& problem);
// The same with every parameter at its default.
AnyEncoding make_encoding(const Registry& registry, const std::string& name,
                          const AnyProblem& problem);
// Every parameter of a component at its default (throws if one is required).
ParameterSet default_parameters(const ComponentInfo& info);

}  // namespace starling
