#pragma once
// Constraint handling: how two solutions compare when some of them are infeasible.
//
// A problem may report, next to its cost, a constraint violation v >= 0 (0 = feasible): how far
// the solution is from feasible, in the problem's own units (for a path: how deep it reaches
// into collision zones, how far it leaves the height band). One rule, chosen per experiment or
// per algorithm, turns (cost, violation) into the verdict every optimizer compares:
//
//   deb      Deb's feasibility rules (Deb 2000): feasible beats infeasible, two feasible compare
//            by cost, two infeasible by violation. No parameter to tune.
//   death    the death penalty of the paper and its public code: an infeasible solution is +inf,
//            and two infeasible ones tie.
//   penalty  a static penalty: cost + weight * violation.
//
// The Run applies the rule (run.hpp); optimizers only compare Fitness values with < and ==,
// so an optimizer written once gets every rule. pymoo's constraint violation and pagmo's
// constrained problems are the models.

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

namespace starling {

// What a problem with constraints answers for one decision vector. `cost` should stay finite
// for infeasible solutions where the problem can measure it (the penalty rule adds to it);
// +inf means no cost could be computed at all.
struct ConstrainedCost {
    double cost = std::numeric_limits<double>::infinity();
    double violation = 0.0;
};

enum class ConstraintRule : std::uint8_t { deb, death, penalty };

// Does the rule read the cost of a solution whose violation is > 0? Deb's rules compare such
// solutions by violation alone and the death penalty not at all, so a problem may skip its soft
// cost terms for them and answer +inf as their cost: the verdicts are the same (a run's reported
// best is evaluated again in full). The penalty adds the violation to that cost: it needs it.
enum class CostOfInfeasible : std::uint8_t { needed, skippable };
CostOfInfeasible cost_of_infeasible(ConstraintRule rule);

struct ConstraintHandling {
    ConstraintRule rule = ConstraintRule::deb;
    double penalty_weight = 1000.0;  // the penalty rule's weight per unit of violation
};

// One evaluation as an optimizer sees it: the problem's cost and violation, and the rule's
// verdict as a pair (tier, value) compared lexicographically. Under deb the tier is 0 for
// feasible solutions (value = cost) and 1 for infeasible ones (value = violation); under death
// and penalty the tier is always 0 and the value is the penalised cost.
struct Fitness {
    double cost = std::numeric_limits<double>::infinity();
    double violation = 0.0;
    int tier = 0;
    double value = std::numeric_limits<double>::infinity();

    bool feasible() const {
        return violation == 0.0 && cost < std::numeric_limits<double>::infinity();
    }
    // Does the verdict say anything? (+inf values, under death or of a problem that could not
    // compute a cost, all tie and carry no ranking information.)
    bool informative() const { return value < std::numeric_limits<double>::infinity(); }
    // What a report shows as the fitness: the cost of a feasible solution, +inf otherwise.
    double reported() const { return feasible() ? cost : std::numeric_limits<double>::infinity(); }

    friend bool operator<(const Fitness& a, const Fitness& b) {
        return a.tier < b.tier || (a.tier == b.tier && a.value < b.value);
    }
    friend bool operator>(const Fitness& a, const Fitness& b) { return b < a; }
    friend bool operator<=(const Fitness& a, const Fitness& b) { return !(b < a); }
    friend bool operator>=(const Fitness& a, const Fitness& b) { return !(a < b); }
    // Equal verdicts (the same tier and value), whatever the costs behind them.
    friend bool operator==(const Fitness& a, const Fitness& b) {
        return a.tier == b.tier && a.value == b.value;
    }
};

// The verdict of `rule` on one evaluation. NaN costs or violations read as +inf.
Fitness judge(ConstrainedCost evaluated, const ConstraintHandling& handling);

// The fitness an optimizer written against the scalar interface (run.evaluate(G, span<double>),
// the pagmo bridge) sees: the value under death and penalty. Deb's rules have no exact scalar
// form; this one keeps a feasible solution's cost and puts an infeasible one at
// deb_infeasible_floor * (1 + log1p(violation)): above every feasible cost below the floor and
// ordered by violation, so a scalar optimizer follows Deb's rules wherever feasible costs stay
// below 1e15.
inline constexpr double deb_infeasible_floor = 1e15;
double scalar_fitness(const Fitness& fitness, const ConstraintHandling& handling);

std::string_view to_string(ConstraintRule rule);
// Throws starling::Error listing the valid names.
ConstraintRule parse_constraint_rule(std::string_view name);

}  // namespace starling
