#include "starling/path_planning/cost/path_cost_term.hpp"

#include "starling/core/registry.hpp"
#include "starling/experiment/yaml_reading.hpp"
#include "starling/path_planning/cost/no_fly_zones.hpp"
#include "starling/path_planning/cost/paper_terms.hpp"
#include "starling/path_planning/scenario/path_model.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace starling::path_planning {

void add_cost_term(Registry& registry, CostTermEntry entry) {
    entry.origin = registry.origin();
    if (entry.key.empty()) entry.key = entry.info.name;
    if (!entry.make)
        throw Error(fmt::format("cost term '{}' from {} has no factory", entry.info.name,
                                registry.origin()));
    if (!(entry.default_weight >= 0.0))
        throw Error(fmt::format("cost term '{}' from {}: default weight {} is not >= 0",
                                entry.info.name, registry.origin(), entry.default_weight));
    ComponentInfo info = entry.info;
    registry.add(ExtensionEntry{cost_term_kind,
                                std::move(info),
                                std::make_shared<const CostTermEntry>(std::move(entry)),
                                {}});
}

const CostTermEntry* find_cost_term(const Registry& registry, const std::string& name) {
    const ExtensionEntry* e = registry.find_extension(cost_term_kind, name);
    // The kind's name stands for the type: only add_cost_term adds entries of this kind.
    return e ? static_cast<const CostTermEntry*>(e->value.get()) : nullptr;
}

std::vector<const CostTermEntry*> cost_terms(const Registry& registry) {
    std::vector<const CostTermEntry*> out;
    for (const ExtensionEntry* e : registry.extensions(cost_term_kind))
        out.push_back(static_cast<const CostTermEntry*>(e->value.get()));
    return out;
}

void register_cost_terms(Registry& registry) {
    // The default weights are the paper's b1..b4 (section 5.1): written here and nowhere else.
    add_cost_term(registry,
                  {{"length", "F1: 3D length of the path (metres)", {}},
                   "F1",
                   5.0,
                   [](const CostTermContext&) { return std::make_unique<LengthTerm>(); }});
    add_cost_term(registry,
                  {{"threats",
                    "F2: danger-band cost of passing near threats, (R + D + S) - d per threat "
                    "and segment (metres); closer than R + D is a collision",
                    {}},
                   "F2",
                   1.0,
                   [](const CostTermContext& c) { return std::make_unique<ThreatTerm>(c.model); }});
    add_cost_term(registry, {{"altitude",
                              "F3: distance of each waypoint's height from the middle of the band "
                              "(metres); leaving the band or coming closer to the ground than the "
                              "clearance anywhere on a segment is infeasible",
                              {}},
                             "F3",
                             10.0,
                             [](const CostTermContext& c) {
                                 return std::make_unique<AltitudeTerm>(c.model);
                             }});
    add_cost_term(registry, {{"smoothness",
                              "F4: turning angles and changes of climb angle above the "
                              "thresholds (degrees)",
                              {}},
                             "F4",
                             1.0,
                             [](const CostTermContext& c) {
                                 return std::make_unique<SmoothnessTerm>(c.model);
                             }});
    add_cost_term(registry, no_fly_zones_entry());
}

const Registry& builtin_cost_terms() {
    static const Registry registry = [] {
        Registry r;
        register_cost_terms(r);
        return r;
    }();
    return registry;
}

namespace {

std::string known_terms(const Registry& registry) {
    std::vector<std::string> names;
    for (const CostTermEntry* e : cost_terms(registry))
        names.push_back(e->info.name);
    return fmt::format("{}", fmt::join(names, ", "));
}

ParameterSet term_parameters(const CostTermEntry& entry, const YAML::Node& node,
                             const ConfigLocation& where) {
    if (!node || node.IsNull() || node.IsScalar()) return resolve_parameters(entry.info, {}, where);
    return resolve_parameters(entry.info, yaml::read_parameters(node, entry.info, {"name"}, where),
                              where);
}

}  // namespace

std::vector<WeightedTerm> resolve_cost_terms(const PathModel& model,
                                             const std::vector<TermRequest>& terms,
                                             const std::vector<WeightRequest>& weights,
                                             const Registry* registry) {
    const Registry& from = registry ? *registry : builtin_cost_terms();
    // The paper's four always come first; a request for one of them sets its parameters.
    std::vector<std::string> names = paper_term_names();
    std::map<std::string, const TermRequest*> requests;
    for (const TermRequest& r : terms) {
        if (!find_cost_term(from, r.name))
            throw ConfigError(r.where, fmt::format("unknown cost term '{}'; known terms: {}",
                                                   r.name, known_terms(from)));
        if (!requests.emplace(r.name, &r).second)
            throw ConfigError(r.where, fmt::format("cost term '{}' is asked for twice", r.name));
        if (std::find(names.begin(), names.end(), r.name) == names.end()) names.push_back(r.name);
    }
    std::map<std::string, double> weight_of;
    for (const WeightRequest& w : weights) {
        if (std::find(names.begin(), names.end(), w.name) == names.end())
            throw ConfigError(
                w.where,
                fmt::format("no cost term '{}' to weight; this scenario's terms: {}{}", w.name,
                            fmt::join(names, ", "),
                            find_cost_term(from, w.name)
                                ? fmt::format(" (add '{}' under cost: terms: to use it)", w.name)
                                : std::string()));
        if (!(w.value >= 0.0) || !std::isfinite(w.value))
            throw ConfigError(
                w.where, fmt::format("a weight must be a finite number >= 0, not {}", w.value));
        weight_of[w.name] = w.value;
    }
    std::vector<WeightedTerm> out;
    for (const std::string& name : names) {
        const CostTermEntry& entry = *find_cost_term(from, name);
        const auto request = requests.find(name);
        const ConfigLocation where = request != requests.end()
                                         ? request->second->where
                                         : ConfigLocation{model.scenario_file.string(), "cost"};
        const ParameterSet parameters = term_parameters(
            entry, request != requests.end() ? request->second->parameters : YAML::Node(), where);
        std::unique_ptr<PathCostTerm> term;
        try {
            term = entry.make(CostTermContext{model, parameters, where});
        } catch (const ConfigError&) {
            throw;
        } catch (const Error& e) {
            throw ConfigError(where, fmt::format("cost term '{}': {}", name, e.what()));
        }
        if (!term) throw ConfigError(where, fmt::format("cost term '{}' built nothing", name));
        const auto weight = weight_of.find(name);
        out.push_back({std::shared_ptr<const PathCostTerm>(std::move(term)),
                       weight != weight_of.end() ? weight->second : entry.default_weight, entry.key,
                       entry.info.name, entry.info.summary});
    }
    return out;
}

}  // namespace starling::path_planning
