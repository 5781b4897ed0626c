#pragma once
// A cost term of the safe mode (PathCostTerm; starling::CostTerm is a named value in results): one
// part of the UAV path cost, with a name, a default weight and its own rule of feasibility and
// violation. The safe cost (safe_cost.hpp) is the weighted sum of a list of terms over one
// PathGeometry: the paper's four first (length F1, threats F2, altitude F3, smoothness F4), then
// the terms the scenario adds under `cost: terms:`. Terms are components of the registry (kind
// "cost-term"): a plugin adds one with add_cost_term() in its register function, as
// examples/cost-term-plugin does; docs/cost-model.md shows how.
//
// Reference mode has no terms: it is the public code's cost, a frozen block (reference_cost.hpp).

#include "starling/core/error.hpp"
#include "starling/core/parameters.hpp"
#include "starling/path_planning/cost/path_geometry.hpp"
#include "starling/path_planning/scenario/scenario.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace starling {
class Registry;
}

namespace starling::path_planning {

struct PathModel;

// What one term gives for one path.
struct TermValue {
    double value = 0.0;  // unweighted; +inf when the path breaks this term's hard constraint
    // The value with each broken constraint counted at its boundary, so finite: what Deb's rules
    // and the penalty compare. Equals value when value is finite.
    double relaxed = 0.0;
};

class PathCostTerm {
  public:
    virtual ~PathCostTerm() = default;
    // A copy for another cost object. A term may keep scratch of its own (the threats term's
    // grid does), so each cost object, one per thread, holds its own copies.
    virtual std::unique_ptr<PathCostTerm> clone() const = 0;
    // May this term make a path infeasible (+inf)? Hard terms are evaluated first, so an
    // evaluation that needs only the verdict can stop at the first that says +inf, and one that
    // needs only the violation (Deb's rules) skips the soft terms of a path that has one: a soft
    // term adds nothing to the violation.
    virtual bool hard() const { return false; }
    // A quick test before the ground is read (the geometry has x, y, agl and the segments, not
    // z): false when the path certainly breaks this term's constraint, so that an evaluation
    // without a breakdown ends before touching the DEM. Must agree with evaluate().
    virtual bool screen(const PathGeometry&) const { return true; }
    // Does evaluate() read the absolute altitudes (path.z)? They cost a DEM lookup per waypoint,
    // so a term that reads only the plane (x, y, the segments, agl) says false and is evaluated
    // before they are loaded, while the DEM lines the cost asked for are on their way. Terms keep
    // their order either way (their violations add up in it).
    virtual bool reads_altitudes() const { return true; }
    // The term on a complete geometry. Adds to `violation` how far the path is from meeting this
    // term's constraint, in the mode's units (nothing when it is met). With stop_early the
    // caller needs only the verdict: a hard term may return +inf as soon as it knows, leaving
    // relaxed and violation unfinished.
    virtual TermValue evaluate(const PathGeometry& path, bool stop_early,
                               double& violation) const = 0;
};

// clone() by copy construction: `class MyTerm : public CopyablePathCostTerm<MyTerm>`.
template <class Derived>
class CopyablePathCostTerm : public PathCostTerm {
  public:
    std::unique_ptr<PathCostTerm> clone() const override {
        return std::make_unique<Derived>(static_cast<const Derived&>(*this));
    }
};

// What a term's factory is given: the model it will evaluate (units, terrain, threats, the
// scenario's cost settings; its term list is not filled yet), the term's parameters resolved
// against its ComponentInfo, and where in the scenario file it was asked for (for errors, and
// to resolve a file it names against the scenario's folder).
struct CostTermContext {
    const PathModel& model;
    const ParameterSet& parameters;
    const ConfigLocation& where;
};

struct CostTermEntry {
    ComponentInfo info;  // name (how a scenario names and weights it), summary, parameters
    std::string key;     // its name in results and the CLI's table; empty: info.name
    double default_weight = 1.0;
    std::function<std::unique_ptr<PathCostTerm>(const CostTermContext&)> make;
    std::string origin;  // set by add_cost_term: the registry's origin (built-in, or a plugin)
};

// A term as the safe cost uses it: a prototype (each cost object clones it), its weight, and
// how results name it.
struct WeightedTerm {
    std::shared_ptr<const PathCostTerm> prototype;
    double weight = 1.0;
    std::string key;      // F1..F4, or the term's name
    std::string name;     // the registered name
    std::string summary;  // what it measures
};

// The registry's kind for cost terms.
inline constexpr const char* cost_term_kind = "cost-term";

// Registers a term (throws starling::Error if the name is taken, naming both origins).
void add_cost_term(Registry& registry, CostTermEntry entry);
// nullptr when the registry holds no term of that name.
const CostTermEntry* find_cost_term(const Registry& registry, const std::string& name);
std::vector<const CostTermEntry*> cost_terms(const Registry& registry);

// The path-planning plugin's own terms: the paper's four (length, threats, altitude,
// smoothness) and no-fly-zones. register_components adds them to the registry; a model built
// without a registry (tests, the Python module) finds them in builtin_cost_terms().
void register_cost_terms(Registry& registry);
const Registry& builtin_cost_terms();

// The paper's four, in their order F1..F4: every safe cost starts with them.
inline const std::vector<std::string>& paper_term_names() {
    static const std::vector<std::string> names{"length", "threats", "altitude", "smoothness"};
    return names;
}

// The safe cost's terms for `model`: the paper's four, then every other requested term in the
// order given, weighted by name (a term not weighted keeps its default). Looks names up in
// `registry`, or in builtin_cost_terms() when it is null. Throws ConfigError naming the file and
// key for an unknown term or weight name, a term asked for twice, or a bad parameter.
std::vector<WeightedTerm> resolve_cost_terms(const PathModel& model,
                                             const std::vector<TermRequest>& terms,
                                             const std::vector<WeightRequest>& weights,
                                             const Registry* registry = nullptr);

}  // namespace starling::path_planning
