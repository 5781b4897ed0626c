#pragma once
// A test problem whose feasible region is a small corner of the box, as in the paper's
// scenarios where nearly every random path crosses a threat: on [0, 1]^4, +inf wherever a
// coordinate exceeds `limit`, else the squared distance to (centre, ..., centre).

#include "starling/core/types.hpp"

#include <limits>
#include <span>
#include <string>

namespace starling::testing {

struct CornerProblem {
    double limit = 0.4;
    double centre = 0.2;
    Bounds box = Bounds::uniform(4, 0.0, 1.0);

    std::string name() const { return "corner"; }
    std::size_t dimension() const { return 4; }
    const Bounds& bounds() const { return box; }
    double evaluate(std::span<const double> x) const {
        double s = 0.0;
        for (double v : x) {
            if (v > limit) return std::numeric_limits<double>::infinity();
            s += (v - centre) * (v - centre);
        }
        return s;
    }
};

}  // namespace starling::testing
