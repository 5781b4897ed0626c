#include "starling/core/constraints.hpp"
#include "starling/core/vector_math.hpp"

#include "starling/core/error.hpp"

#include <fmt/format.h>

#include <cmath>

namespace starling {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// NaN is never a cost or a violation: it reads as +inf, so comparisons stay a strict weak order.
double sane(double x) {
    return std::isnan(x) ? infinity : x;
}

}  // namespace

Fitness judge(ConstrainedCost evaluated, const ConstraintHandling& handling) {
    Fitness f;
    f.cost = sane(evaluated.cost);
    f.violation = std::max(0.0, sane(evaluated.violation));
    const bool feasible = f.violation == 0.0;
    switch (handling.rule) {
        case ConstraintRule::deb:
            f.tier = feasible ? 0 : 1;
            f.value = feasible ? f.cost : f.violation;
            break;
        case ConstraintRule::death:
            f.value = feasible ? f.cost : infinity;
            break;
        case ConstraintRule::penalty:
            f.value = feasible ? f.cost : sane(f.cost + handling.penalty_weight * f.violation);
            break;
    }
    return f;
}

CostOfInfeasible cost_of_infeasible(ConstraintRule rule) {
    return rule == ConstraintRule::penalty ? CostOfInfeasible::needed : CostOfInfeasible::skippable;
}

double scalar_fitness(const Fitness& fitness, const ConstraintHandling& handling) {
    if (handling.rule != ConstraintRule::deb || fitness.tier == 0) return fitness.value;
    // log1p keeps the violation's full relative precision at this magnitude.
    return deb_infeasible_floor * (1.0 + vector_math::log1p(fitness.violation));
}

std::string_view to_string(ConstraintRule rule) {
    switch (rule) {
        case ConstraintRule::deb:
            return "deb";
        case ConstraintRule::death:
            return "death";
        case ConstraintRule::penalty:
            return "penalty";
    }
    return "deb";
}

ConstraintRule parse_constraint_rule(std::string_view name) {
    if (name == "deb") return ConstraintRule::deb;
    if (name == "death") return ConstraintRule::death;
    if (name == "penalty") return ConstraintRule::penalty;
    throw Error(
        fmt::format("unknown constraint rule '{}': expected one of deb, death, penalty", name));
}

}  // namespace starling
