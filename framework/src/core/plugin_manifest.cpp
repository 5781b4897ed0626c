#include "starling/core/plugin_manifest.hpp"

#include "starling/core/error.hpp"
#include "starling/core/plugin.hpp"
#include "starling/core/random.hpp"
#include "starling/version_config.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <memory>
#include <mutex>

namespace starling {

namespace {

using nlohmann::json;

constexpr int manifest_format = 1;

// What identifies the library a manifest was written from: its size and the 64-bit FNV-1a hash
// of its bytes (random.hpp's, the one the seeds use; a change detector, not a defence: the
// library is the code that runs, and it is checked as any plugin is when it is opened).
json fingerprint_of(const std::string& library) {
    std::ifstream in(library, std::ios::binary);
    if (!in) throw Error(fmt::format("plugin {}: cannot be read", library));
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    return {{"size", bytes.size()}, {"fnv1a64", fmt::format("{:016x}", fnv1a64(bytes))}};
}

json stamp() {
    return {{"format", manifest_format},
            {"abi", STARLING_PLUGIN_ABI},
            {"framework_version", STARLING_VERSION},
            {"build_tag", STARLING_PLUGIN_BUILD_TAG}};
}

// ---- writing ------------------------------------------------------------------------------

// An algorithm's info as its plugin wrote it: the registry appended the run's settings
// (run_settings.hpp), and will again when the manifest's entry is added.
ComponentInfo as_registered(ComponentInfo info) {
    const auto& run_names = run_parameter_names();
    std::erase_if(info.parameters, [&](const ParameterSpec& p) {
        return std::find(run_names.begin(), run_names.end(), p.name) != run_names.end();
    });
    return info;
}

json describe(const Registry& registry) {
    json m = json::object();
    m["algorithms"] = json::array();
    for (const auto& [name, e] : registry.algorithms())
        m["algorithms"].push_back(
            {{"info", to_json(as_registered(e.info))},
             {"default_encoding", e.default_encoding},
             {"reference", e.reference},
             {"run_defaults",
              {{"constraints", std::string(to_string(e.run_defaults.constraints))},
               {"penalty_weight", e.run_defaults.penalty_weight},
               {"initialization", std::string(to_string(e.run_defaults.initialization))}}}});
    m["problems"] = json::array();
    for (const auto& [name, e] : registry.problems())
        m["problems"].push_back(
            {{"info", to_json(e.info)}, {"own_default_label", bool(e.default_label)}});
    m["encodings"] = json::array();
    for (const auto& [name, e] : registry.encodings())
        m["encodings"].push_back({{"info", to_json(e.info)}});
    m["operators"] = json::array();
    for (const auto& [name, e] : registry.operators())
        m["operators"].push_back({{"info", to_json(e.info)}});
    m["commands"] = json::array();
    for (const auto& [name, e] : registry.commands())
        m["commands"].push_back({{"name", e.name}, {"summary", e.summary}});
    return m;
}

// ---- reading ------------------------------------------------------------------------------

RunDefaults run_defaults_from(const json& j) {
    RunDefaults d;
    d.constraints = parse_constraint_rule(j.at("constraints").get<std::string>());
    d.penalty_weight = j.at("penalty_weight").get<double>();
    d.initialization = parse_initialization(j.at("initialization").get<std::string>());
    return d;
}

// The library behind a manifest's entries, opened the first time one of them is made. Its
// components go into a registry of their own; the entries registered from the manifest forward
// to them by name. Copies of the registry share it.
class DeferredLibrary {
  public:
    DeferredLibrary(std::string library, std::string manifest, json described)
        : library_(std::move(library)),
          manifest_(std::move(manifest)),
          described_(std::move(described)) {}

    const Registry& components() const {
        // A failed load leaves the flag unset: the next use tries again and reports again.
        std::call_once(opened_, [this] {
            Registry loaded;
            load_plugin_library(library_, loaded);
            // The fingerprint makes this all but impossible; say so plainly if it happens.
            if (describe(loaded) != described_)
                throw Error(fmt::format(
                    "plugin {}: it no longer registers what its manifest {} lists; rebuild "
                    "the plugin, or delete the manifest",
                    library_, manifest_));
            components_ = std::move(loaded);
        });
        return components_;
    }

  private:
    std::string library_;
    std::string manifest_;
    json described_;
    mutable std::once_flag opened_;
    mutable Registry components_;
};

// The entries a manifest's "components" describe, each forwarding to `library`. Read whole
// before any is registered, so that a malformed manifest is told apart from a name that
// collides.
struct DescribedEntries {
    std::vector<AlgorithmEntry> algorithms;
    std::vector<ProblemEntry> problems;
    std::vector<EncodingEntry> encodings;
    std::vector<OperatorEntry> operators;
    std::vector<CommandEntry> commands;

    void add_to(Registry& registry) const {
        for (const auto& e : algorithms)
            registry.add(e);
        for (const auto& e : problems)
            registry.add(e);
        for (const auto& e : encodings)
            registry.add(e);
        for (const auto& e : operators)
            registry.add(e);
        for (const auto& e : commands)
            registry.add(e);
    }
};

DescribedEntries entries_described(const json& described,
                                   const std::shared_ptr<const DeferredLibrary>& library) {
    DescribedEntries out;
    for (const json& a : described.at("algorithms")) {
        AlgorithmEntry entry;
        entry.info = component_info_from_json(a.at("info"));
        entry.default_encoding = a.at("default_encoding").get<std::string>();
        entry.reference = a.at("reference").get<std::string>();
        entry.run_defaults = run_defaults_from(a.at("run_defaults"));
        entry.make = [library, name = entry.info.name](const ParameterSet& p, const Registry& r) {
            return library->components().algorithm(name).make(p, r);
        };
        out.algorithms.push_back(std::move(entry));
    }
    for (const json& pj : described.at("problems")) {
        ProblemEntry entry;
        entry.info = component_info_from_json(pj.at("info"));
        entry.make = [library, name = entry.info.name](const ParameterSet& p,
                                                       const ProblemContext& c) {
            return library->components().problem(name).make(p, c);
        };
        if (pj.at("own_default_label").get<bool>())
            entry.default_label = [library, name = entry.info.name](const ParameterSet& p) {
                return library->components().problem(name).default_label(p);
            };
        out.problems.push_back(std::move(entry));
    }
    for (const json& e : described.at("encodings")) {
        EncodingEntry entry;
        entry.info = component_info_from_json(e.at("info"));
        entry.make = [library, name = entry.info.name](const ParameterSet& p,
                                                       const EncodingContext& c) {
            return library->components().encoding(name).make(p, c);
        };
        out.encodings.push_back(std::move(entry));
    }
    for (const json& o : described.at("operators")) {
        OperatorEntry entry;
        entry.info = component_info_from_json(o.at("info"));
        entry.make = [library, name = entry.info.name](const ParameterSet& p) {
            return library->components().variation_operator(name).make(p);
        };
        out.operators.push_back(std::move(entry));
    }
    for (const json& c : described.at("commands")) {
        CommandEntry entry;
        entry.name = c.at("name").get<std::string>();
        entry.summary = c.at("summary").get<std::string>();
        entry.run = [library, name = entry.name](const std::vector<std::string>& args,
                                                 const Registry& r) {
            return library->components().find_command(name)->run(args, r);
        };
        out.commands.push_back(std::move(entry));
    }
    return out;
}

}  // namespace

std::filesystem::path manifest_path_for(const std::filesystem::path& library) {
    return library.parent_path() / (library.stem().string() + ".manifest.json");
}

json make_plugin_manifest(const std::filesystem::path& library) {
    Registry registry;
    const auto loaded = load_plugin_library(library, registry);
    if (!loaded) throw Error(fmt::format("plugin {}: not loaded", library.string()));
    if (const auto kinds = registry.extension_kinds(); !kinds.empty())
        throw Error(fmt::format(
            "plugin {}: registers {} entries, which a manifest cannot stand in for; load it "
            "without a manifest",
            loaded->path, kinds.front()));
    json manifest = stamp();
    manifest["plugin"] = loaded->name;
    manifest["library"] = fingerprint_of(loaded->path);
    manifest["components"] = describe(registry);

    // The entries the manifest gives must be the plugin's own, value for value: read them back.
    Registry read_back;
    read_back.add_plugin(loaded->path, [&](Registry& r) {
        entries_described(manifest["components"], nullptr).add_to(r);
    });
    if (describe(read_back) != manifest["components"] || to_json(read_back) != to_json(registry))
        throw Error(
            fmt::format("plugin {}: its components do not survive being written to a "
                        "manifest (a parameter value JSON cannot hold?)",
                        loaded->path));
    return manifest;
}

std::optional<LoadedPlugin> register_from_manifest(const std::string& library, Registry& registry) {
    const std::filesystem::path manifest_file = manifest_path_for(library);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(manifest_file, ec)) return std::nullopt;
    json manifest;
    try {
        std::ifstream in(manifest_file);
        manifest = json::parse(in);
        // Written for another starling, or from another build of the library: not this one's.
        const json ours = stamp();
        for (const auto& [key, value] : ours.items())
            if (manifest.at(key) != value) return std::nullopt;
        if (manifest.at("library") != fingerprint_of(library)) return std::nullopt;
    } catch (const std::exception&) {
        return std::nullopt;  // unreadable or cut short: the library itself is the truth
    }
    DescribedEntries entries;
    try {
        entries =
            entries_described(manifest.at("components"),
                              std::make_shared<const DeferredLibrary>(
                                  library, manifest_file.string(), manifest.at("components")));
    } catch (const std::exception&) {
        return std::nullopt;  // a malformed entry: open the library instead
    }
    registry.add_plugin(library, [&](Registry& r) { entries.add_to(r); });
    return LoadedPlugin{library, manifest.at("plugin").get<std::string>(),
                        manifest.at("framework_version").get<std::string>()};
}

}  // namespace starling
