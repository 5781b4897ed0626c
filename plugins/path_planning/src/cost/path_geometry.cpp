#include "starling/path_planning/cost/path_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace starling::path_planning {

PathGeometry::PathGeometry(std::size_t points)
    : x(points),
      y(points),
      z(points),
      agl(points),
      dx(points - 1),
      dy(points - 1),
      horizontal(points - 1),
      box(points - 1) {}

void PathGeometry::load_plane(const std::array<double, 3>& start, std::span<const double> waypoints,
                              const std::array<double, 3>& goal) {
    const std::size_t last = points() - 1;
    x[0] = start[0];
    y[0] = start[1];
    agl[0] = start[2];
    for (std::size_t k = 1, i = 0; k < last; ++k, i += 3) {
        x[k] = waypoints[i];
        y[k] = waypoints[i + 1];
        agl[k] = waypoints[i + 2];
    }
    x[last] = goal[0];
    y[last] = goal[1];
    agl[last] = goal[2];
    for (std::size_t s = 0; s < last; ++s) {
        const double sx = x[s + 1] - x[s], sy = y[s + 1] - y[s];
        dx[s] = sx;
        dy[s] = sy;
        horizontal[s] = std::sqrt(sx * sx + sy * sy);
        box[s] = {std::min(x[s], x[s + 1]), std::max(x[s], x[s + 1]), std::min(y[s], y[s + 1]),
                  std::max(y[s], y[s + 1])};
    }
}

}  // namespace starling::path_planning
