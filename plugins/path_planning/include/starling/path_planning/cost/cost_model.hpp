#pragma once
// What the UAV problem evaluates: a cost model, fixed when the problem is built. Two exist:
// ReferenceCost (the public code's cost, a frozen block that matches it bit for bit) and
// SafeCost (the weighted sum of a list of cost terms in metres: path_cost_term.hpp). Both read the
// path through the same PathGeometry and name their terms the same way, so the problem, the
// CLI's term table, results and the report take the names from terms() alone.

#include "starling/core/constraints.hpp"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace starling::path_planning {

// A term as results and tables name it.
struct TermName {
    std::string key;      // F1..F4 for the paper's four, else the term's registered name
    std::string name;     // length, threats, altitude, smoothness, ...
    std::string summary;  // what it measures
};

// What one evaluation reports besides the total.
struct CostBreakdown {
    std::vector<double> terms;  // unweighted, in terms() order; +inf for a broken constraint
    double total = 0.0;         // the weighted sum; +inf when any hard constraint is broken
    bool feasible = false;
    // How far the path is from feasible (0 when it is), in the mode's units.
    double violation = 0.0;
    // The total with each hard constraint's term at its boundary value instead of +inf (what
    // the penalty and Deb's rules compare); equals total for a feasible path.
    double relaxed_total = 0.0;
};

class CostModel {
  public:
    virtual ~CostModel() = default;
    // A copy with its own scratch, for another thread.
    virtual std::unique_ptr<CostModel> clone() const = 0;
    virtual const std::vector<TermName>& terms() const = 0;
    // x: the N decision points interleaved (x, y, height above ground) in the mode's units. The
    // weighted cost, +inf when infeasible; stops at the first broken hard constraint.
    virtual double evaluate(std::span<const double> x) const = 0;
    // Every term, the total, the violation and the relaxed total.
    virtual void evaluate(std::span<const double> x, CostBreakdown& breakdown) const = 0;
    // The relaxed total and the violation, for the constraint rules: per evaluation, so it
    // allocates nothing (the breakdown behind it is the cost object's scratch). With
    // `skippable` the soft terms (length, smoothness) of a path whose violation is > 0 are
    // left out and its cost is +inf: Deb's rules and the death penalty compare such paths by
    // violation alone (constraints.hpp). The violation is the same bits either way.
    virtual ConstrainedCost evaluate_constrained(std::span<const double> x,
                                                 CostOfInfeasible need) const = 0;
};

}  // namespace starling::path_planning
