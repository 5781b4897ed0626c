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
      box(points - 1),
      group_box((points - 1 + segments_per_group - 1) / segments_per_group) {}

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
    for (std::size_t g = 0; g < group_box.size(); ++g) {
        const std::size_t first = g * segments_per_group;
        const std::size_t end = std::min(first + segments_per_group, last);
        SegmentBox b = box[first];
        for (std::size_t s = first + 1; s < end; ++s) {
            b.x_min = std::min(b.x_min, box[s].x_min);
            b.x_max = std::max(b.x_max, box[s].x_max);
            b.y_min = std::min(b.y_min, box[s].y_min);
            b.y_max = std::max(b.y_max, box[s].y_max);
        }
        group_box[g] = b;
    }
}

}  // namespace starling::path_planning
