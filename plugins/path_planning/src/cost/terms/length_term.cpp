#include "starling/path_planning/cost/paper_terms.hpp"

#include <cmath>

namespace starling::path_planning {

TermValue LengthTerm::evaluate(const PathGeometry& path, bool, double&) const {
    double length = 0.0;
    for (std::size_t s = 0; s < path.segments(); ++s) {
        const double dx = path.dx[s], dy = path.dy[s], dz = path.z[s + 1] - path.z[s];
        length += std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    return {length, length};
}

}  // namespace starling::path_planning
