#include "starling/path_planning/cost/safe_cost.hpp"

#include "starling/core/error.hpp"

#include <cmath>
#include <limits>

namespace starling::path_planning {

namespace {
constexpr double infinity = std::numeric_limits<double>::infinity();
}

SafeCost::SafeCost(std::shared_ptr<const PathModel> model)
    : model_(std::move(model)), terrain_(model_->terrain.get()), path_(model_->nodes) {
    const PathModel& m = *model_;
    if (m.mode != CostMode::safe) throw Error("SafeCost needs a model built for safe mode");
    if (m.terms.empty()) throw Error("SafeCost needs the model's cost terms (resolve_cost_terms)");
    for (const WeightedTerm& t : m.terms) {
        slots_.push_back({t.prototype->clone(), t.weight});
        names_.push_back({t.key, t.name, t.summary});
    }
    for (std::size_t i = 0; i < slots_.size(); ++i)
        if (slots_[i].term->hard()) order_.push_back(i);
    for (std::size_t i = 0; i < slots_.size(); ++i)
        if (!slots_[i].term->hard()) order_.push_back(i);
    values_.resize(slots_.size());
    start_altitude_ = *m.altitude(m.start[0], m.start[1], m.start[2]);
    goal_altitude_ = *m.altitude(m.goal[0], m.goal[1], m.goal[2]);
}

SafeCost::SafeCost(const SafeCost& other)
    : model_(other.model_),
      terrain_(other.terrain_),
      order_(other.order_),
      names_(other.names_),
      start_altitude_(other.start_altitude_),
      goal_altitude_(other.goal_altitude_),
      path_(other.path_),
      values_(other.values_) {
    for (const Slot& s : other.slots_)
        slots_.push_back({s.term->clone(), s.weight});
}

std::unique_ptr<CostModel> SafeCost::clone() const {
    return std::make_unique<SafeCost>(*this);
}

bool SafeCost::load_plane(std::span<const double> x) const {
    const std::size_t waypoints = model_->waypoints();
    if (x.size() != 3 * waypoints) throw Error("uav-path: decision vector of the wrong size");
    for (std::size_t i = 0; i < x.size(); i += 3) {
        if (!terrain_->inside_map(x[i], x[i + 1]) || !std::isfinite(x[i + 2])) return false;
        // The DEM is read at scattered places: ask for the lines now, so that the terms that
        // need no ground run while they arrive.
        terrain_->prefetch(x[i], x[i + 1]);
    }
    path_.load_plane(model_->start, x, model_->goal);
    return true;
}

void SafeCost::load_altitudes() const {
    const std::size_t last = path_.points() - 1;
    path_.z[0] = start_altitude_;
    for (std::size_t k = 1; k < last; ++k)
        path_.z[k] = path_.agl[k] + terrain_->height_at(path_.x[k], path_.y[k]);
    path_.z[last] = goal_altitude_;
}

void SafeCost::load_altitudes_for(const PathCostTerm& term, bool& loaded) const {
    // The terms of the plane go first while the DEM lines asked for in load_plane arrive: in
    // the paper's order the threats come before the altitude term.
    if (loaded || !term.reads_altitudes()) return;
    load_altitudes();
    loaded = true;
}

double SafeCost::weighted_sum(bool relaxed) const {
    // In the terms' order, whatever order they were evaluated in: the sum is the same bits as
    // the paper's b1 F1 + b2 F2 + b3 F3 + b4 F4.
    double total = 0.0;
    for (std::size_t i = 0; i < slots_.size(); ++i)
        total += slots_[i].weight * (relaxed ? values_[i].relaxed : values_[i].value);
    return total;
}

double SafeCost::evaluate(std::span<const double> x) const {
    if (!load_plane(x)) return infinity;
    for (const Slot& s : slots_)
        if (!s.term->screen(path_)) return infinity;
    bool altitudes = false;
    double violation = 0.0;
    for (std::size_t i : order_) {
        load_altitudes_for(*slots_[i].term, altitudes);
        values_[i] = slots_[i].term->evaluate(path_, true, violation);
        if (values_[i].value == infinity) return infinity;
    }
    return weighted_sum(false);
}

bool SafeCost::evaluate_terms(CostOfInfeasible need, double& violation, bool& feasible) const {
    // The hard terms come first in order_, and only they add to the violation: once they are
    // done, a path with a violation needs nothing more when its cost is not read.
    bool altitudes = false;
    violation = 0.0;
    feasible = true;
    for (std::size_t i : order_) {
        const Slot& slot = slots_[i];
        if (need == CostOfInfeasible::skippable && violation > 0.0 && !slot.term->hard())
            return false;
        load_altitudes_for(*slot.term, altitudes);
        values_[i] = slot.term->evaluate(path_, false, violation);
        feasible = feasible && values_[i].value < infinity;
    }
    return true;
}

void SafeCost::evaluate(std::span<const double> x, CostBreakdown& b) const {
    b.terms.resize(slots_.size());
    if (!load_plane(x)) {
        std::fill(b.terms.begin(), b.terms.end(), infinity);
        b.total = b.violation = b.relaxed_total = infinity;
        b.feasible = false;
        return;
    }
    double violation = 0.0;
    bool feasible = true;
    evaluate_terms(CostOfInfeasible::needed, violation, feasible);
    for (std::size_t i = 0; i < slots_.size(); ++i)
        b.terms[i] = values_[i].value;
    b.feasible = feasible;
    b.total = feasible ? weighted_sum(false) : infinity;
    b.violation = violation;
    b.relaxed_total = feasible ? b.total : weighted_sum(true);
}

ConstrainedCost SafeCost::evaluate_constrained(std::span<const double> x,
                                               CostOfInfeasible need) const {
    if (!load_plane(x)) return {infinity, infinity};
    double violation = 0.0;
    bool feasible = true;
    if (!evaluate_terms(need, violation, feasible)) return {infinity, violation};
    // The breakdown's relaxed total: the total of a feasible path, each broken constraint at its
    // boundary otherwise.
    return {weighted_sum(!feasible), violation};
}

}  // namespace starling::path_planning
