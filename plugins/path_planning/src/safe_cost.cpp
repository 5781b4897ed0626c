#include "starling/path_planning/safe_cost.hpp"

#include "starling/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace starling::path_planning {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr double degrees_per_radian = 180.0 / std::numbers::pi;

inline double atan2d(double y, double x) {
    return degrees_per_radian * std::atan2(y, x);
}

inline double horizontal_distance_to_segment(double cx, double cy, double ax, double ay, double bx,
                                             double by, double length) {
    if (length > 0.0) {
        const double abx = bx - ax, aby = by - ay;
        const double t = ((cx - ax) * abx + (cy - ay) * aby) / (length * length);
        if (t <= 0.0) return std::hypot(cx - ax, cy - ay);
        if (t >= 1.0) return std::hypot(cx - bx, cy - by);
        return std::abs(abx * (cy - ay) - aby * (cx - ax)) / length;
    }
    return std::hypot(cx - ax, cy - ay);
}

// Distance from a point to the solid cylinder {horizontal distance <= radius, altitude <= top}.
inline double distance_to_cylinder(double x, double y, double z, double cx, double cy,
                                   double radius, double top) {
    const double outside = std::hypot(x - cx, y - cy) - radius;
    if (z <= top) return std::max(outside, 0.0);
    if (outside <= 0.0) return z - top;
    return std::hypot(outside, z - top);
}

}  // namespace

SafeCost::SafeCost(std::shared_ptr<const PathModel> model, bool threat_index)
    : model_(std::move(model)), terrain_(model_->terrain.get()) {
    if (model_->mode != CostMode::safe) throw Error("SafeCost needs a model built for safe mode");
    const PathModel& m = *model_;
    for (const Threat& t : m.threats)
        threats_.push_back({t.x, t.y, t.radius, t.radius + m.drone_size,
                            t.radius + m.drone_size + m.danger_distance, t.top.value_or(infinity)});
    {
        std::vector<double> x, y, reach;
        for (const ThreatZone& t : threats_) {
            x.push_back(t.x);
            y.push_back(t.y);
            reach.push_back(t.outer * (1.0 + 1e-12));
        }
        if (threat_index) grid_ = detail::ThreatGrid(x, y, reach);
    }
    start_altitude_ = *m.altitude(m.start[0], m.start[1], m.start[2]);
    goal_altitude_ = *m.altitude(m.goal[0], m.goal[1], m.goal[2]);
    sample_step_ = std::min(terrain_->spacing_x(), terrain_->spacing_y());
    const std::size_t n = m.nodes;
    px_.resize(n);
    py_.resize(n);
    pz_.resize(n);
    agl_.resize(n);
    sx_.resize(n - 1);
    sy_.resize(n - 1);
    sl_.resize(n - 1);
}

double SafeCost::cylinder_clearance(const double a[3], const double b[3], double cx, double cy,
                                    double radius, double top) {
    // The distance to a convex set is convex along a line, so a golden-section search over the
    // segment finds its minimum.
    auto at = [&](double t) {
        return distance_to_cylinder(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]),
                                    a[2] + t * (b[2] - a[2]), cx, cy, radius, top);
    };
    constexpr double ratio = 0.6180339887498949;
    double lo = 0.0, hi = 1.0;
    double t1 = hi - ratio * (hi - lo), t2 = lo + ratio * (hi - lo);
    double f1 = at(t1), f2 = at(t2);
    for (int i = 0; i < 60; ++i) {
        if (f1 <= f2) {
            hi = t2;
            t2 = t1;
            f2 = f1;
            t1 = hi - ratio * (hi - lo);
            f1 = at(t1);
        } else {
            lo = t1;
            t1 = t2;
            f1 = f2;
            t2 = lo + ratio * (hi - lo);
            f2 = at(t2);
        }
    }
    return std::min({f1, f2, at(0.0), at(1.0)});
}

bool SafeCost::samples_clear_ground(std::size_t s, std::size_t level, std::size_t first,
                                    std::size_t last, double samples) const {
    const double clearance = model_->ground_clearance;
    const double ax = px_[s], ay = py_[s], az = pz_[s];
    const double dz = pz_[s + 1] - az;
    const std::size_t run = Terrain::block_pixels(level);
    for (std::size_t begin = first; begin <= last; begin += run) {
        const std::size_t end = std::min(begin + run - 1, last);
        const double t0 = double(begin) / samples, t1 = double(end) / samples;
        const double lowest = std::min(az + t0 * dz, az + t1 * dz);
        const float highest = terrain_->block_maximum(level, ax + t0 * sx_[s], ay + t0 * sy_[s],
                                                      ax + t1 * sx_[s], ay + t1 * sy_[s]);
        if (lowest - clearance >= double(highest) + 1e-6) continue;  // clearly high enough
        if (level > 0) {
            if (!samples_clear_ground(s, level - 1, begin, end, samples)) return false;
            continue;
        }
        for (std::size_t k = begin; k <= end; ++k) {
            const double t = double(k) / samples;
            const double ground = terrain_->height_at(ax + t * sx_[s], ay + t * sy_[s]);
            if (az + t * dz - ground < clearance) return false;
        }
    }
    return true;
}

bool SafeCost::segment_clears_ground(std::size_t s) const {
    // Samples every sample_step_ or less, at t = k / samples (the end points are checked with
    // the waypoints). Runs of b samples span at most one block of b x b pixels in each
    // direction, so a run whose lowest altitude clears the highest pixel of the blocks it
    // touches needs no sampling: the answer is the same as sampling it, only sooner.
    const double samples = std::ceil(sl_[s] / sample_step_);
    if (samples < 2.0) return true;
    return samples_clear_ground(s, Terrain::block_levels - 1, 1, std::size_t(samples) - 1, samples);
}

double SafeCost::ground_shortfall(std::size_t s) const {
    const double samples = std::ceil(sl_[s] / sample_step_);
    double worst = 0.0;
    for (double k = 1.0; k < samples; k += 1.0) {
        const double t = k / samples;
        const double ground = terrain_->height_at(px_[s] + t * sx_[s], py_[s] + t * sy_[s]);
        const double agl = pz_[s] + t * (pz_[s + 1] - pz_[s]) - ground;
        worst = std::max(worst, model_->ground_clearance - agl);
    }
    return worst;
}

SafeCost::ThreatTally SafeCost::threat_cost(std::size_t points, bool stop_at_collision) const {
    ThreatTally tally;
    // One threat and one segment; true when the evaluation may stop (a collision).
    auto pair = [&](const ThreatZone& t, std::size_t s) {
        const double ax = px_[s], ay = py_[s], bx = px_[s + 1], by = py_[s + 1];
        const double gap = std::max(std::max(std::min(ax, bx) - t.x, t.x - std::max(ax, bx)),
                                    std::max(std::min(ay, by) - t.y, t.y - std::max(ay, by)));
        if (gap > t.outer * (1.0 + 1e-12)) return false;
        double d;
        if (std::max(pz_[s], pz_[s + 1]) <= t.top) {
            d = horizontal_distance_to_segment(t.x, t.y, ax, ay, bx, by, sl_[s]);
        } else {
            const double a[3] = {ax, ay, pz_[s]}, b[3] = {bx, by, pz_[s + 1]};
            d = t.radius + cylinder_clearance(a, b, t.x, t.y, t.radius, t.top);
        }
        if (d > t.outer) return false;
        if (d <= t.collision) {
            ++tally.collisions;
            tally.depth += t.collision - d;
            return stop_at_collision;
        }
        tally.band += t.outer - d;
        return false;
    };
    const std::size_t segments = points - 1;
    detail::for_each_near_pair(
        grid_, threats_.size(), segments,
        [&](std::size_t s, double& x0, double& x1, double& y0, double& y1) {
            x0 = std::min(px_[s], px_[s + 1]);
            x1 = std::max(px_[s], px_[s + 1]);
            y0 = std::min(py_[s], py_[s + 1]);
            y1 = std::max(py_[s], py_[s + 1]);
        },
        [&](std::size_t t, std::size_t s) { return pair(threats_[t], s); });
    return tally;
}

double SafeCost::smoothness_cost(std::size_t points) const {
    const PathModel& m = *model_;
    const std::size_t segments = points - 1;
    auto nonzero = [&](std::size_t s) { return sx_[s] != 0.0 || sy_[s] != 0.0; };
    double cost = 0.0;
    int before = -1;  // the last segment with a horizontal extent, up to the current vertex
    for (std::size_t v = 1; v + 1 < points; ++v) {
        if (nonzero(v - 1)) before = int(v - 1);
        std::size_t after = v;
        while (after < segments && !nonzero(after))
            ++after;
        // Heading change across the vertex; a vertical segment keeps the heading it had.
        if (before >= 0 && after < segments) {
            const auto s1 = std::size_t(before);
            const double cross = std::abs(sx_[s1] * sy_[after] - sy_[s1] * sx_[after]);
            const double dot = sx_[s1] * sx_[after] + sy_[s1] * sy_[after];
            const double turn = atan2d(cross, dot);
            if (turn > m.turn_threshold) cost += m.turn_weight * turn;
        }
        const double climb1 = atan2d(pz_[v] - pz_[v - 1], sl_[v - 1]);
        const double climb2 = atan2d(pz_[v + 1] - pz_[v], sl_[v]);
        const double change = std::abs(climb2 - climb1);
        if (change > m.climb_threshold) cost += m.climb_weight * change;
    }
    return cost;
}

double SafeCost::evaluate(std::span<const double> x, CostBreakdown* breakdown) const {
    const PathModel& m = *model_;
    const std::size_t waypoints = m.points();
    const std::size_t points = waypoints + 2;
    if (x.size() != 3 * waypoints) throw Error("uav-path: decision vector of the wrong size");
    const double middle = (m.altitude_max + m.altitude_min) / 2.0;
    const double lowest = std::max(m.altitude_min, m.ground_clearance);

    px_[0] = m.start[0];
    py_[0] = m.start[1];
    pz_[0] = start_altitude_;
    agl_[0] = m.start[2];
    double altitude_cost = 0.0;  // eq. 3 summed, whether or not in the band
    double out_of_band = 0.0;    // metres outside [max(h_min, clearance), h_max], summed
    // The height band needs no ground: checked first, with the waypoints' pixels prefetched,
    // so a path outside the band ends before the DEM is read.
    for (std::size_t k = 0, i = 0; k < waypoints; ++k, i += 3) {
        const double X = x[i], Y = x[i + 1], h = x[i + 2];
        if (!terrain_->inside_map(X, Y) || !std::isfinite(h)) {
            if (breakdown)
                *breakdown = {
                    {infinity, infinity, infinity, infinity}, infinity, false, infinity, infinity};
            return infinity;
        }
        terrain_->prefetch(X, Y);
        // Eq. 3: inside the band costs the distance to its middle; outside is infeasible.
        altitude_cost += std::abs(h - middle);
        out_of_band += h < lowest ? lowest - h : (h > m.altitude_max ? h - m.altitude_max : 0.0);
    }
    if (!breakdown && out_of_band > 0.0) return infinity;
    for (std::size_t k = 0, i = 0; k < waypoints; ++k, i += 3) {
        const double X = x[i], Y = x[i + 1], h = x[i + 2];
        px_[k + 1] = X;
        py_[k + 1] = Y;
        pz_[k + 1] = h + terrain_->height_at(X, Y);
        agl_[k + 1] = h;
    }
    px_[points - 1] = m.goal[0];
    py_[points - 1] = m.goal[1];
    pz_[points - 1] = goal_altitude_;
    agl_[points - 1] = m.goal[2];

    double length = 0.0;
    for (std::size_t s = 0; s + 1 < points; ++s) {
        const double dx = px_[s + 1] - px_[s], dy = py_[s + 1] - py_[s], dz = pz_[s + 1] - pz_[s];
        length += std::sqrt(dx * dx + dy * dy + dz * dz);
        sx_[s] = dx;
        sy_[s] = dy;
        sl_[s] = std::sqrt(dx * dx + dy * dy);
    }

    const ThreatTally tally = threat_cost(points, breakdown == nullptr);
    if (!breakdown && tally.collisions) return infinity;
    double below_clearance = 0.0;
    for (std::size_t s = 0; s + 1 < points; ++s) {
        if (segment_clears_ground(s)) continue;
        if (!breakdown) return infinity;
        below_clearance += ground_shortfall(s);
    }
    const bool feasible = out_of_band == 0.0 && tally.collisions == 0 && below_clearance == 0.0;

    const double smoothness = smoothness_cost(points);
    auto weighted = [&](double threats, double altitude) {
        return m.weights[0] * length + m.weights[1] * threats + m.weights[2] * altitude +
               m.weights[3] * smoothness;
    };
    const double total = feasible ? weighted(tally.band, altitude_cost) : infinity;
    if (breakdown) {
        const std::array<double, 4> terms{
            length, tally.collisions ? infinity : tally.band,
            out_of_band > 0.0 || below_clearance > 0.0 ? infinity : altitude_cost, smoothness};
        *breakdown = {terms, total, feasible, tally.depth + out_of_band + below_clearance,
                      feasible ? total
                               : weighted(tally.band + double(tally.collisions) * m.danger_distance,
                                          altitude_cost)};
    }
    return total;
}

ConstrainedCost SafeCost::evaluate_constrained(std::span<const double> x) const {
    CostBreakdown b;
    evaluate(x, &b);
    return {b.relaxed_total, b.violation};
}

}  // namespace starling::path_planning
