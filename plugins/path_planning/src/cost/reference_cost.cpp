#include "starling/path_planning/cost/reference_cost.hpp"

#include "starling/core/error.hpp"
#include "starling/core/vector_math.hpp"
#include "starling/path_planning/cost/angles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace starling::path_planning {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// DistP2S.m: distance from point (cx, cy) to the segment a-b, in the public code's arithmetic.
inline double distance_to_segment(double cx, double cy, double ax, double ay, double bx, double by,
                                  double length) {
    if (length != 0.0) {
        const double abx = bx - ax, aby = by - ay;
        const double dot_b = (ax - bx) * (cx - bx) + (ay - by) * (cy - by);
        const double dot_a = abx * (cx - ax) + aby * (cy - ay);
        if (dot_b * dot_a >= 0.0) {
            const double det = abx * (cy - ay) - aby * (cx - ax);
            return std::abs(det) / length;
        }
        return std::min(std::sqrt((ax - cx) * (ax - cx) + (ay - cy) * (ay - cy)),
                        std::sqrt((bx - cx) * (bx - cx) + (by - cy) * (by - cy)));
    }
    return std::sqrt((ax - cx) * (ax - cx) + (ay - cy) * (ay - cy));
}

}  // namespace

ReferenceCost::ReferenceCost(std::shared_ptr<const PathModel> model)
    : model_(std::move(model)), terrain_(model_->terrain.get()), path_(model_->nodes) {
    if (model_->mode != CostMode::reference)
        throw Error("ReferenceCost needs a model built for reference mode");
    for (const Threat& t : model_->threats)
        threats_.push_back(
            {t.x, t.y, t.radius + model_->drone_size,
             t.radius + model_->drone_size + model_->danger_distance,
             (t.radius + model_->drone_size + model_->danger_distance) * (1.0 + 1e-12)});
    {
        std::vector<double> x, y, reach;
        for (const ThreatBand& t : threats_) {
            x.push_back(t.x);
            y.push_back(t.y);
            reach.push_back(t.reach);
        }
        if (model_->threat_index) grid_ = detail::ThreatGrid(x, y, reach);
    }
    start_altitude_ = *model_->altitude(model_->start[0], model_->start[1], model_->start[2]);
    goal_altitude_ = *model_->altitude(model_->goal[0], model_->goal[1], model_->goal[2]);
    altitude_middle_ = (model_->altitude_max + model_->altitude_min) / 2.0;
    const std::size_t n = model_->nodes;
    ground_index_.resize(n - 2);
    previous_nonzero_.resize(n - 1);
    next_nonzero_.resize(n - 1);
    turn_.resize(n);
    climb_.resize(n);
    for (auto* v : {&turn_y_, &turn_x_, &turn_angle_})
        v->resize(n);
    for (auto* v : {&climb_y_, &climb_x_, &climb_angle_})
        v->resize(2 * n);
    scratch_.terms.resize(4);
}

std::unique_ptr<CostModel> ReferenceCost::clone() const {
    return std::make_unique<ReferenceCost>(*this);
}

const std::vector<TermName>& ReferenceCost::terms() const {
    static const std::vector<TermName> names{
        {"F1", "length", "3D length of the path (pixels and metres, as the public code adds them)"},
        {"F2", "threats", "danger-band cost near threats, (R + D + S) - d (pixels)"},
        {"F3", "altitude", "distance of each height from the middle of the band (metres)"},
        {"F4", "smoothness", "turning and climb-angle changes above 45 degrees (degrees)"}};
    return names;
}

ReferenceCost::ThreatTally ReferenceCost::threat_cost(bool stop_at_collision) const {
    // MyCost.m's order: threats outside, segments inside.
    ThreatTally tally;
    // One threat and one segment; true when the evaluation may stop (a collision).
    // The distance to the segment is at least the distance to its bounding box: a threat
    // clearly farther than the outer band costs nothing.
    auto far = [](const ThreatBand& t, const SegmentBox& b) {
        const double gap = std::max(std::max(b.x_min - t.x, t.x - b.x_max),
                                    std::max(b.y_min - t.y, t.y - b.y_max));
        return gap > t.reach;
    };
    auto pair = [&](const ThreatBand& t, std::size_t s) {
        if (far(t, path_.box[s])) return false;
        const double d = distance_to_segment(t.x, t.y, path_.x[s], path_.y[s], path_.x[s + 1],
                                             path_.y[s + 1], path_.horizontal[s]);
        if (d > t.outer) return false;
        if (d < t.collision) {
            ++tally.collisions;
            tally.depth += t.collision - d;
            return stop_at_collision;
        }
        tally.band += t.outer - d;
        return false;
    };
    detail::for_each_near_pair(
        grid_, threats_.size(), path_,
        [&](std::size_t t, const SegmentBox& b) { return far(threats_[t], b); },
        [&](std::size_t t, std::size_t s) { return pair(threats_[t], s); });
    return tally;
}

double ReferenceCost::smoothness_cost() const {
    const std::size_t points = path_.points();
    const std::size_t segments = path_.segments();
    const auto& dx = path_.dx;
    const auto& dy = path_.dy;
    const auto& horizontal = path_.horizontal;
    const auto& z = path_.z;
    // The nearest non-zero horizontal projection at or before / at or after each segment
    // (MyCost.m's two search loops), -1 when there is none (the zero vector).
    int last = -1;
    for (std::size_t s = 0; s < segments; ++s) {
        if (dx[s] != 0.0 || dy[s] != 0.0) last = int(s);
        previous_nonzero_[s] = last;
    }
    last = -1;
    for (std::size_t s = segments; s-- > 0;) {
        if (dx[s] != 0.0 || dy[s] != 0.0) last = int(s);
        next_nonzero_[s] = last;
    }
    // The public code's thresholds are 45 degrees for both (threshold_degrees). First
    // the angles that count (or may count) and their arc tangents' arguments, then the arc
    // tangents in two calls, then the sum in the public code's order.
    std::size_t turns = 0, climbs = 0;
    for (std::size_t v = 1; v + 1 < points; ++v) {
        const int s1 = previous_nonzero_[v - 1];
        const int s2 = next_nonzero_[v];
        const double ax = s1 >= 0 ? dx[std::size_t(s1)] : 0.0;
        const double ay = s1 >= 0 ? dy[std::size_t(s1)] : 0.0;
        const double al = s1 >= 0 ? horizontal[std::size_t(s1)] : 0.0;
        const double bx = s2 >= 0 ? dx[std::size_t(s2)] : 0.0;
        const double by = s2 >= 0 ? dy[std::size_t(s2)] : 0.0;
        const double bl = s2 >= 0 ? horizontal[std::size_t(s2)] : 0.0;

        // Turning angle atan2d(|seg1 x seg2|, seg1 . seg2), 0 when either is the zero vector.
        const double cross = std::abs(ax * by - ay * bx);
        const double dot = ax * bx + ay * by;
        turn_[v] = angle_test_.compare(cross, dot);
        if (turn_[v] != AngleVerdict::below) {
            turn_y_[turns] = cross;
            turn_x_[turns] = dot;
            ++turns;
        }

        // Climb angles: vertical differences of the actual points over the (possibly
        // substituted) horizontal lengths; their change is the angle between the segments'
        // (length, rise) directions.
        const double rise1 = z[v] - z[v - 1];
        const double rise2 = z[v + 1] - z[v];
        climb_[v] = compare_climbs(angle_test_, al, rise1, bl, rise2);
        if (climb_[v] != AngleVerdict::below) {
            climb_y_[climbs] = rise2;
            climb_x_[climbs] = bl;
            climb_y_[climbs + 1] = rise1;
            climb_x_[climbs + 1] = al;
            climbs += 2;
        }
    }
    vector_math::atan2(std::span(turn_y_.data(), turns), std::span(turn_x_.data(), turns),
                       std::span(turn_angle_.data(), turns));
    vector_math::atan2(std::span(climb_y_.data(), climbs), std::span(climb_x_.data(), climbs),
                       std::span(climb_angle_.data(), climbs));
    double cost = 0.0;
    std::size_t t = 0, c = 0;
    for (std::size_t v = 1; v + 1 < points; ++v) {
        if (turn_[v] != AngleVerdict::below) {
            const double turning = degrees_per_radian * turn_angle_[t++];
            if (turn_[v] == AngleVerdict::above || turning > threshold_degrees) cost += turning;
        }
        if (climb_[v] != AngleVerdict::below) {
            const double change = std::abs(degrees_per_radian * climb_angle_[c] -
                                           degrees_per_radian * climb_angle_[c + 1]);
            c += 2;
            if (climb_[v] == AngleVerdict::above || change > threshold_degrees) cost += change;
        }
    }
    return cost;
}

bool ReferenceCost::load_plane(std::span<const double> x) const {
    const std::size_t waypoints = model_->waypoints();
    if (x.size() != 3 * waypoints) throw Error("uav-path: decision vector of the wrong size");
    const std::size_t columns = terrain_->columns();
    const double max_column = double(columns), max_row = double(terrain_->rows());
    const float* heights = terrain_->data();
    for (std::size_t k = 0, i = 0; k < waypoints; ++k, i += 3) {
        const double X = x[i], Y = x[i + 1];
        // MATLAB's round (halves away from zero) lands on [1, columns] exactly for X in
        // [0.5, columns + 0.5); there it equals truncating X + 0.5, which is exact below 2^52
        // or rounds only across a power of two, where both give the same integer.
        // Off the grid the public code would fail to index H: the path is infeasible.
        if (!(X >= 0.5 && X < max_column + 0.5 && Y >= 0.5 && Y < max_row + 0.5)) return false;
        // Through a signed integer: the values are far below 2^63, and x86-64 converts to a
        // signed one in one instruction, to an unsigned one with a test and a branch.
        const auto column = std::size_t(std::int64_t(X + 0.5));
        const auto row = std::size_t(std::int64_t(Y + 0.5));
        ground_index_[k] = (row - 1) * columns + column - 1;
        // The DEM is megabytes read at scattered places: ask for the line now, so that the
        // threat cost, which needs no height, runs while it arrives.
        __builtin_prefetch(heights + ground_index_[k]);
    }
    path_.load_plane(model_->start, x, model_->goal);
    return true;
}

void ReferenceCost::load_heights(std::span<const double> x, double& altitude_cost,
                                 double& below_ground) const {
    const std::size_t waypoints = model_->waypoints();
    const float* heights = terrain_->data();
    auto& z = path_.z;
    z[0] = start_altitude_;
    altitude_cost = 0.0;
    below_ground = 0.0;
    for (std::size_t k = 0, i = 2; k < waypoints; ++k, i += 3) {
        const double Z = x[i];
        const float ground = heights[ground_index_[k]];
        z[k + 1] = double(float(Z) + ground);  // single precision, as MATLAB's double + single
        altitude_cost += std::abs(Z - altitude_middle_);
        if (Z < 0.0) below_ground -= Z;  // MyCost.m: J3 = inf
    }
    z[waypoints + 1] = goal_altitude_;
}

double ReferenceCost::evaluate(std::span<const double> x) const {
    return evaluate(x, nullptr, CostOfInfeasible::skippable);
}

void ReferenceCost::evaluate(std::span<const double> x, CostBreakdown& breakdown) const {
    evaluate(x, &breakdown, CostOfInfeasible::needed);
}

double ReferenceCost::evaluate(std::span<const double> x, CostBreakdown* breakdown,
                               CostOfInfeasible need) const {
    if (!load_plane(x)) {
        if (breakdown) {
            breakdown->terms.assign(4, infinity);
            breakdown->total = breakdown->violation = breakdown->relaxed_total = infinity;
            breakdown->feasible = false;
        }
        return infinity;
    }
    // The terms are independent sums, so their order changes no value. The threat cost comes
    // first: it needs no height, and a collision (+inf) ends an evaluation without the DEM.
    const ThreatTally tally = threat_cost(breakdown == nullptr);
    const double threats = tally.collisions ? infinity : tally.band;
    if (!breakdown && threats == infinity) return infinity;

    double altitude_cost = 0.0, below_ground = 0.0;
    load_heights(x, altitude_cost, below_ground);
    const double finite_altitude = altitude_cost;
    if (below_ground > 0.0) altitude_cost = infinity;
    if (!breakdown && altitude_cost == infinity) return infinity;
    if (breakdown && need == CostOfInfeasible::skippable && tally.depth + below_ground > 0.0) {
        // The violation is all the rule reads of this path: length and smoothness are left out.
        breakdown->total = breakdown->relaxed_total = infinity;
        breakdown->feasible = false;
        breakdown->violation = tally.depth + below_ground;
        return infinity;
    }

    double length = 0.0;
    for (std::size_t s = 0; s < path_.segments(); ++s) {
        const double dx = path_.dx[s], dy = path_.dy[s], dz = path_.z[s + 1] - path_.z[s];
        length += std::sqrt(dx * dx + dy * dy + dz * dz);
    }

    const double smoothness = smoothness_cost();
    // MyCost.m's weights b1..b4 (reference_cost_settings()).
    static constexpr std::array<double, 4> b{5.0, 1.0, 10.0, 1.0};
    const double total = b[0] * length + b[1] * threats + b[2] * altitude_cost + b[3] * smoothness;
    if (breakdown) {
        breakdown->terms.assign({length, threats, altitude_cost, smoothness});
        breakdown->total = total;
        breakdown->feasible = total < infinity;
        breakdown->violation = tally.depth + below_ground;
        // Each collision counts the band's edge value (R + D + S) - (R + D) = S.
        const double relaxed_threats =
            tally.band + double(tally.collisions) * model_->danger_distance;
        breakdown->relaxed_total = tally.collisions || below_ground > 0.0
                                       ? b[0] * length + b[1] * relaxed_threats +
                                             b[2] * finite_altitude + b[3] * smoothness
                                       : total;
    }
    return total;
}

ConstrainedCost ReferenceCost::evaluate_constrained(std::span<const double> x,
                                                    CostOfInfeasible need) const {
    evaluate(x, &scratch_, need);
    return {scratch_.relaxed_total, scratch_.violation};
}

}  // namespace starling::path_planning
