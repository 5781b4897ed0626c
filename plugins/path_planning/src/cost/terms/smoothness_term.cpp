#include "starling/path_planning/cost/angles.hpp"
#include "starling/path_planning/cost/paper_terms.hpp"

#include <cmath>

namespace starling::path_planning {

SmoothnessTerm::SmoothnessTerm(const PathModel& model)
    : turn_weight_(model.turn_weight),
      climb_weight_(model.climb_weight),
      turn_threshold_(model.turn_threshold),
      climb_threshold_(model.climb_threshold) {}

TermValue SmoothnessTerm::evaluate(const PathGeometry& path, bool, double&) const {
    const std::size_t points = path.points();
    const std::size_t segments = path.segments();
    auto nonzero = [&](std::size_t s) { return path.dx[s] != 0.0 || path.dy[s] != 0.0; };
    double cost = 0.0;
    int before = -1;  // the last segment with a horizontal extent, up to the current vertex
    // Each segment's climb angle serves the two vertices at its ends: computed once, carried
    // from one vertex to the next (the same call on the same numbers, so the same bits).
    double climb2 = points > 2 ? atan2d(path.z[1] - path.z[0], path.horizontal[0]) : 0.0;
    for (std::size_t v = 1; v + 1 < points; ++v) {
        if (nonzero(v - 1)) before = int(v - 1);
        std::size_t after = v;
        while (after < segments && !nonzero(after))
            ++after;
        // Heading change across the vertex; a vertical segment keeps the heading it had.
        if (before >= 0 && after < segments) {
            const auto s1 = std::size_t(before);
            const double cross =
                std::abs(path.dx[s1] * path.dy[after] - path.dy[s1] * path.dx[after]);
            const double dot = path.dx[s1] * path.dx[after] + path.dy[s1] * path.dy[after];
            const double turn = atan2d(cross, dot);
            if (turn > turn_threshold_) cost += turn_weight_ * turn;
        }
        const double climb1 = climb2;
        climb2 = atan2d(path.z[v + 1] - path.z[v], path.horizontal[v]);
        const double change = std::abs(climb2 - climb1);
        if (change > climb_threshold_) cost += climb_weight_ * change;
    }
    return {cost, cost};
}

}  // namespace starling::path_planning
