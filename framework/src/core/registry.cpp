#include "starling/core/registry.hpp"

#include "starling/core/run_settings.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

namespace starling {

namespace {

template <class Map>
std::string names_of(const Map& map) {
    std::vector<std::string> names;
    for (const auto& [name, entry] : map)
        names.push_back(name);
    return names.empty() ? "(none)" : fmt::format("{}", fmt::join(names, ", "));
}

template <class Entry>
const std::string& name_of(const Entry& e) {
    return e.info.name;
}
const std::string& name_of(const CommandEntry& e) {
    return e.name;
}

template <class Map, class Entry>
void add_entry(Map& map, Entry entry, const std::string& kind, const std::string& origin) {
    entry.origin = origin;
    const std::string name = name_of(entry);
    if (name.empty()) throw Error(fmt::format("{} registered from {} has no name", kind, origin));
    if (auto it = map.find(name); it != map.end())
        throw Error(fmt::format("{} '{}' from {} is already registered by {}", kind, name, origin,
                                it->second.origin));
    map.emplace(name, std::move(entry));
}

template <class Map>
const auto& lookup(const Map& map, const std::string& name, const std::string& kind) {
    auto it = map.find(name);
    if (it == map.end())
        throw Error(fmt::format("unknown {} '{}'; known {}s: {}", kind, name, kind, names_of(map)));
    return it->second;
}

}  // namespace

void Registry::add(AlgorithmEntry entry) {
    // Every algorithm, a plugin's too, gets the settings the Run applies (run_settings.hpp).
    for (const ParameterSpec& spec : run_parameters(entry.run_defaults)) {
        if (entry.info.find(spec.name))
            throw Error(
                fmt::format("algorithm '{}' (from {}) declares a parameter '{}', a name "
                            "reserved for the run's own settings",
                            entry.info.name, origin_, spec.name));
        entry.info.parameters.push_back(spec);
    }
    add_entry(algorithms_, std::move(entry), "algorithm", origin_);
}
void Registry::add(ProblemEntry entry) {
    add_entry(problems_, std::move(entry), "problem", origin_);
}
void Registry::add(EncodingEntry entry) {
    add_entry(encodings_, std::move(entry), "encoding", origin_);
}
void Registry::add(OperatorEntry entry) {
    add_entry(operators_, std::move(entry), "operator", origin_);
}
void Registry::add(CommandEntry entry) {
    add_entry(commands_, std::move(entry), "command", origin_);
}
void Registry::add_plugin(const std::string& file, const std::function<void(Registry&)>& add) {
    Registry trial = *this;
    trial.set_origin(file);
    try {
        add(trial);
    } catch (const std::exception& e) {
        throw Error(fmt::format("plugin {}: {}", file, e.what()));
    }
    trial.set_origin(origin_);
    trial.plugins_.insert(file);
    *this = std::move(trial);
}

void Registry::add(ExtensionEntry entry) {
    if (entry.kind.empty()) throw Error(fmt::format("an extension from {} has no kind", origin_));
    if (!entry.value)
        throw Error(
            fmt::format("{} '{}' from {} holds nothing", entry.kind, entry.info.name, origin_));
    const std::string kind = entry.kind;
    add_entry(extensions_[kind], std::move(entry), kind, origin_);
}

const ExtensionEntry* Registry::find_extension(const std::string& kind,
                                               const std::string& name) const {
    const auto of_kind = extensions_.find(kind);
    if (of_kind == extensions_.end()) return nullptr;
    const auto it = of_kind->second.find(name);
    return it == of_kind->second.end() ? nullptr : &it->second;
}

std::vector<std::string> Registry::extension_kinds() const {
    std::vector<std::string> kinds;
    for (const auto& [kind, entries] : extensions_)
        if (!entries.empty()) kinds.push_back(kind);
    return kinds;
}

std::vector<std::string> listed_kinds(const Registry& registry) {
    std::vector<std::string> kinds{"algorithms", "problems", "encodings"};
    for (const std::string& k : registry.extension_kinds())
        kinds.push_back(k + "s");
    return kinds;
}

nlohmann::json to_json(const Registry& registry, const std::vector<std::string>& kinds) {
    const auto wanted = [&](const std::string& k) {
        return kinds.empty() || std::find(kinds.begin(), kinds.end(), k) != kinds.end();
    };
    const auto described = [](const ComponentInfo& info, const std::string& origin) {
        nlohmann::json item = to_json(info);
        item["origin"] = origin;
        return item;
    };
    nlohmann::json j = nlohmann::json::object();
    if (wanted("algorithms")) {
        j["algorithms"] = nlohmann::json::array();
        for (const auto& [name, e] : registry.algorithms()) {
            nlohmann::json item = described(e.info, e.origin);
            item["default_encoding"] = e.default_encoding;
            item["reference"] = e.reference;
            j["algorithms"].push_back(item);
        }
    }
    if (wanted("problems")) {
        j["problems"] = nlohmann::json::array();
        for (const auto& [name, e] : registry.problems())
            j["problems"].push_back(described(e.info, e.origin));
    }
    if (wanted("encodings")) {
        j["encodings"] = nlohmann::json::array();
        for (const auto& [name, e] : registry.encodings())
            j["encodings"].push_back(described(e.info, e.origin));
    }
    for (const std::string& kind : registry.extension_kinds()) {
        if (!wanted(kind + "s")) continue;
        j[kind + "s"] = nlohmann::json::array();
        for (const ExtensionEntry* e : registry.extensions(kind))
            j[kind + "s"].push_back(described(e->info, e->origin));
    }
    return j;
}

std::vector<const ExtensionEntry*> Registry::extensions(const std::string& kind) const {
    std::vector<const ExtensionEntry*> out;
    if (const auto of_kind = extensions_.find(kind); of_kind != extensions_.end())
        for (const auto& [name, entry] : of_kind->second)
            out.push_back(&entry);
    return out;
}

const AlgorithmEntry& Registry::algorithm(const std::string& name) const {
    return lookup(algorithms_, name, "algorithm");
}
const ProblemEntry& Registry::problem(const std::string& name) const {
    return lookup(problems_, name, "problem");
}
const EncodingEntry& Registry::encoding(const std::string& name) const {
    return lookup(encodings_, name, "encoding");
}
const AlgorithmEntry* Registry::find_algorithm(const std::string& name) const {
    auto it = algorithms_.find(name);
    return it == algorithms_.end() ? nullptr : &it->second;
}
const ProblemEntry* Registry::find_problem(const std::string& name) const {
    auto it = problems_.find(name);
    return it == problems_.end() ? nullptr : &it->second;
}
const EncodingEntry* Registry::find_encoding(const std::string& name) const {
    auto it = encodings_.find(name);
    return it == encodings_.end() ? nullptr : &it->second;
}
const OperatorEntry& Registry::variation_operator(const std::string& name) const {
    return lookup(operators_, name, "operator");
}
const CommandEntry* Registry::find_command(const std::string& name) const {
    auto it = commands_.find(name);
    return it == commands_.end() ? nullptr : &it->second;
}

ParameterSet default_parameters(const ComponentInfo& info) {
    return resolve_parameters(info, {}, ConfigLocation{"<defaults>", info.name});
}

AnyEncoding make_encoding(const Registry& registry, const std::string& name,
                          const ParameterSet& parameters, const AnyProblem& problem) {
    const EncodingEntry& entry = registry.encoding(name);
    EncodingContext context{problem.bounds(), problem.anchor()};
    return entry.make(parameters, context);
}

AnyEncoding make_encoding(const Registry& registry, const std::string& name,
                          const AnyProblem& problem) {
    return make_encoding(registry, name, default_parameters(registry.encoding(name).info), problem);
}

}  // namespace starling
