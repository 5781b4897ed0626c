#pragma once
// What one evaluation of a path cost reports besides the total.

#include <array>

namespace starling::path_planning {

struct CostBreakdown {
    // F1 length, F2 threats, F3 altitude, F4 smoothness: unweighted (J1..J4 of the public code).
    std::array<double, 4> terms{};
    double total = 0.0;  // b1 F1 + b2 F2 + b3 F3 + b4 F4; +inf when any term is infinite
    bool feasible = false;
    // How far the path is from feasible (0 when it is): see uav_path_problem.hpp.
    double violation = 0.0;
    // The total with each hard constraint's term at its boundary value instead of +inf (what
    // the penalty and Deb's rules compare); equals total for a feasible path.
    double relaxed_total = 0.0;
};

}  // namespace starling::path_planning
