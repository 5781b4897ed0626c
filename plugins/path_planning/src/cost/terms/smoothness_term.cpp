#include "starling/core/vector_math.hpp"
#include "starling/path_planning/cost/angles.hpp"
#include "starling/path_planning/cost/paper_terms.hpp"

#include <cmath>
#include <tuple>
#include <utility>

namespace starling::path_planning {

namespace {

// The cosine and sine of a threshold in degrees strictly between 0 and 180, where compare()
// can decide; (0, 0) otherwise, which leaves every angle to the arc tangent.
std::pair<double, double> threshold_direction(double degrees) {
    if (!(degrees > 0.0 && degrees < 180.0)) return {0.0, 0.0};
    const double radians = degrees / degrees_per_radian;
    return {vector_math::cos(radians), vector_math::sin(radians)};
}

}  // namespace

SmoothnessTerm::SmoothnessTerm(const PathModel& model)
    : turn_weight_(model.turn_weight),
      climb_weight_(model.climb_weight),
      turn_threshold_(model.turn_threshold),
      climb_threshold_(model.climb_threshold) {
    std::tie(turn_cos_, turn_sin_) = threshold_direction(turn_threshold_);
    std::tie(climb_cos_, climb_sin_) = threshold_direction(climb_threshold_);
}

SmoothnessTerm::Angle SmoothnessTerm::compare(double cross, double dot, double c, double s) {
    // With (cross, dot) = |a||b| (sin phi, cos phi), phi in [0, pi], and the threshold T in
    // (0, pi): phi > T exactly when sin(phi - T) = (cross c - dot s) / (|a||b|) > 0. The
    // margin, 1e-10 of |cross| + |dot| >= |a||b|, is a million times the rounding of either
    // way of deciding (a few ulps of |a||b| here; an ulp of the arc tangent there).
    if (c == 0.0 && s == 0.0) return Angle::close_call;
    const double gap = cross * c - dot * s;
    if (std::abs(gap) > 1e-10 * (cross + std::abs(dot)))
        return gap > 0.0 ? Angle::above : Angle::below;
    return Angle::close_call;
}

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
        // The change of climb angle at v is the angle between (length, rise) of the segments on
        // either side; atan2(0, 0) = 0 reads as the direction (1, 0).
        const double h1 = path.horizontal[v - 1], r1 = rise_[v - 1];
        const double h2 = path.horizontal[v], r2 = rise_[v];
        const double u1 = (h1 == 0.0 && r1 == 0.0) ? 1.0 : h1;
        const double u2 = (h2 == 0.0 && r2 == 0.0) ? 1.0 : h2;
        climb_verdict_[v] =
            compare(std::abs(u1 * r2 - r1 * u2), u1 * u2 + r1 * r2, climb_cos_, climb_sin_);
        if (climb_verdict_[v] != Angle::below) climb_needed_[v - 1] = climb_needed_[v] = 1;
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
        const Angle verdict = compare(cross, dot, turn_cos_, turn_sin_);
        if (verdict == Angle::below) continue;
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
            if (turn_verdict_[t] == Angle::above || turn > turn_threshold_)
                cost += turn_weight_ * turn;
            ++t;
        }
        if (climb_verdict_[v] == Angle::below) continue;
        const double change =
            std::abs(degrees_per_radian * climb_[v] - degrees_per_radian * climb_[v - 1]);
        if (climb_verdict_[v] == Angle::above || change > climb_threshold_)
            cost += climb_weight_ * change;
    }
    return {cost, cost};
}

}  // namespace starling::path_planning
