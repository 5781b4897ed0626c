#include "starling/core/vector_math.hpp"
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
    if (points < 3) return {0.0, 0.0};
    if (rise_.size() < segments) {
        for (auto* v : {&rise_, &climb_, &cross_, &dot_, &turn_})
            v->resize(segments);
        turn_vertex_.resize(segments);
    }
    auto nonzero = [&](std::size_t s) { return path.dx[s] != 0.0 || path.dy[s] != 0.0; };

    // The angles first, each kind as one batch on the vector units (vector_math.hpp): the climb
    // angle of every segment (each serves the vertices at its two ends), and the heading change
    // at every vertex that has a segment with a horizontal extent on both sides (a vertical
    // segment keeps the heading it had).
    for (std::size_t s = 0; s < segments; ++s)
        rise_[s] = path.z[s + 1] - path.z[s];
    vector_math::atan2(std::span(rise_.data(), segments), path.horizontal,
                       std::span(climb_.data(), segments));
    std::size_t turns = 0;
    int before = -1;  // the last segment with a horizontal extent, up to the current vertex
    for (std::size_t v = 1; v + 1 < points; ++v) {
        if (nonzero(v - 1)) before = int(v - 1);
        std::size_t after = v;
        while (after < segments && !nonzero(after))
            ++after;
        if (before < 0 || after == segments) continue;
        const auto s1 = std::size_t(before);
        cross_[turns] = std::abs(path.dx[s1] * path.dy[after] - path.dy[s1] * path.dx[after]);
        dot_[turns] = path.dx[s1] * path.dx[after] + path.dy[s1] * path.dy[after];
        turn_vertex_[turns++] = v;
    }
    vector_math::atan2(std::span(cross_.data(), turns), std::span(dot_.data(), turns),
                       std::span(turn_.data(), turns));

    // Then the sum, vertex by vertex: the turn, then the change of climb.
    double cost = 0.0;
    for (std::size_t v = 1, t = 0; v + 1 < points; ++v) {
        if (t < turns && turn_vertex_[t] == v) {
            const double turn = degrees_per_radian * turn_[t++];
            if (turn > turn_threshold_) cost += turn_weight_ * turn;
        }
        const double change =
            std::abs(degrees_per_radian * climb_[v] - degrees_per_radian * climb_[v - 1]);
        if (change > climb_threshold_) cost += climb_weight_ * change;
    }
    return {cost, cost};
}

}  // namespace starling::path_planning
