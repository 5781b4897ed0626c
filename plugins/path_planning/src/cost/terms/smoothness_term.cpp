#include "starling/core/vector_math.hpp"
#include "starling/path_planning/cost/angles.hpp"
#include "starling/path_planning/cost/paper_terms.hpp"

#include <cmath>

namespace starling::path_planning {

SmoothnessTerm::SmoothnessTerm(const PathModel& model)
    : turn_weight_(model.turn_weight),
      climb_weight_(model.climb_weight),
      turn_threshold_(model.turn_threshold),
      climb_threshold_(model.climb_threshold),
      turn_test_(model.turn_threshold),
      climb_test_(model.climb_threshold) {}

TermValue SmoothnessTerm::evaluate(const PathGeometry& path, bool, double&) const {
    const std::size_t points = path.points();
    const std::size_t segments = path.segments();
    if (points < 3) return {0.0, 0.0};
    if (rise_.size() < segments) {
        for (auto* v :
             {&rise_, &climb_, &cross_, &dot_, &turn_, &climb_y_, &climb_x_, &climb_angle_})
            v->resize(segments);
        turn_vertex_.resize(segments);
        climb_segment_.resize(segments);
        turn_verdict_.resize(segments);
        climb_verdict_.resize(points);
        climb_needed_.resize(segments);
    }
    auto nonzero = [&](std::size_t s) { return path.dx[s] != 0.0 || path.dy[s] != 0.0; };

    // Which angles count, first: most are clearly under their threshold, and those need no arc
    // tangent. The others are computed as two batches on the vector units (vector_math.hpp):
    // the climb angles of the segments next to a climb change that counts (or may), and the
    // heading changes that count (or may) at the vertices with a segment with a horizontal
    // extent on both sides (a vertical segment keeps the heading it had).
    for (std::size_t s = 0; s < segments; ++s) {
        rise_[s] = path.z[s + 1] - path.z[s];
        climb_needed_[s] = 0;
    }
    for (std::size_t v = 1; v + 1 < points; ++v) {
        climb_verdict_[v] = compare_climbs(climb_test_, path.horizontal[v - 1], rise_[v - 1],
                                           path.horizontal[v], rise_[v]);
        if (climb_verdict_[v] != AngleVerdict::below) climb_needed_[v - 1] = climb_needed_[v] = 1;
    }
    std::size_t climbs = 0;
    for (std::size_t s = 0; s < segments; ++s) {
        if (!climb_needed_[s]) continue;
        climb_y_[climbs] = rise_[s];
        climb_x_[climbs] = path.horizontal[s];
        climb_segment_[climbs++] = s;
    }
    vector_math::atan2(std::span(climb_y_.data(), climbs), std::span(climb_x_.data(), climbs),
                       std::span(climb_angle_.data(), climbs));
    for (std::size_t k = 0; k < climbs; ++k)
        climb_[climb_segment_[k]] = climb_angle_[k];

    std::size_t turns = 0;
    int before = -1;  // the last segment with a horizontal extent, up to the current vertex
    for (std::size_t v = 1; v + 1 < points; ++v) {
        if (nonzero(v - 1)) before = int(v - 1);
        std::size_t after = v;
        while (after < segments && !nonzero(after))
            ++after;
        if (before < 0 || after == segments) continue;
        const auto s1 = std::size_t(before);
        const double cross = std::abs(path.dx[s1] * path.dy[after] - path.dy[s1] * path.dx[after]);
        const double dot = path.dx[s1] * path.dx[after] + path.dy[s1] * path.dy[after];
        const AngleVerdict verdict = turn_test_.compare(cross, dot);
        if (verdict == AngleVerdict::below) continue;
        cross_[turns] = cross;
        dot_[turns] = dot;
        turn_verdict_[turns] = verdict;
        turn_vertex_[turns++] = v;
    }
    vector_math::atan2(std::span(cross_.data(), turns), std::span(dot_.data(), turns),
                       std::span(turn_.data(), turns));

    // Then the sum, vertex by vertex: the turn, then the change of climb.
    double cost = 0.0;
    for (std::size_t v = 1, t = 0; v + 1 < points; ++v) {
        if (t < turns && turn_vertex_[t] == v) {
            const double turn = degrees_per_radian * turn_[t];
            if (turn_verdict_[t] == AngleVerdict::above || turn > turn_threshold_)
                cost += turn_weight_ * turn;
            ++t;
        }
        if (climb_verdict_[v] == AngleVerdict::below) continue;
        const double change =
            std::abs(degrees_per_radian * climb_[v] - degrees_per_radian * climb_[v - 1]);
        if (climb_verdict_[v] == AngleVerdict::above || change > climb_threshold_)
            cost += climb_weight_ * change;
    }
    return {cost, cost};
}

}  // namespace starling::path_planning
