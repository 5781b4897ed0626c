#include "starling/path_planning/cost/paper_terms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace starling::path_planning {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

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

ThreatTerm::ThreatTerm(const PathModel& m) : danger_distance_(m.danger_distance) {
    for (const Threat& t : m.threats)
        zones_.push_back({t.x, t.y, t.radius, t.radius + m.drone_size,
                          t.radius + m.drone_size + m.danger_distance, t.top.value_or(infinity)});
    for (const Zone& z : zones_)
        any_top_ = any_top_ || z.top != infinity;
    if (!m.threat_index) return;
    std::vector<double> x, y, reach;
    for (const Zone& z : zones_) {
        x.push_back(z.x);
        y.push_back(z.y);
        reach.push_back(z.outer * (1.0 + 1e-12));
    }
    grid_ = detail::ThreatGrid(x, y, reach);
}

double ThreatTerm::cylinder_clearance(const double a[3], const double b[3], double cx, double cy,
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

TermValue ThreatTerm::evaluate(const PathGeometry& path, bool stop_early, double& violation) const {
    double band = 0.0;  // (R + D + S) - d per pair within the band
    std::size_t collisions = 0;
    double depth = 0.0;  // summed (R + D) - d over the colliding pairs
    // One threat and one segment; true when the evaluation may stop (a collision).
    auto far = [](const Zone& t, const SegmentBox& box) {
        const double gap = std::max(std::max(box.x_min - t.x, t.x - box.x_max),
                                    std::max(box.y_min - t.y, t.y - box.y_max));
        return gap > t.outer * (1.0 + 1e-12);
    };
    auto pair = [&](const Zone& t, std::size_t s) {
        if (far(t, path.box[s])) return false;
        const double ax = path.x[s], ay = path.y[s], bx = path.x[s + 1], by = path.y[s + 1];
        double d = horizontal_distance_to_segment(t.x, t.y, ax, ay, bx, by, path.horizontal[s]);
        if (t.top != infinity && std::max(path.z[s], path.z[s + 1]) > t.top) {
            // Part of the segment is above the top. Every point of it is at least its
            // horizontal distance to the axis less the radius beside the cylinder, and at least
            // the segment's lowest altitude less the top above it: a segment beyond the band by
            // that bound is beyond it in fact, and the search over the segment (a hundred and
            // more hypot calls) is not needed to say so. The margin covers the rounding of the
            // bound and of the search; the pair is ignored as the search would have it.
            const double beside = std::max(d - t.radius, 0.0);
            const double above = std::max(std::min(path.z[s], path.z[s + 1]) - t.top, 0.0);
            if (t.radius + std::sqrt(beside * beside + above * above) > t.outer * (1.0 + 1e-12))
                return false;
            const double a[3] = {ax, ay, path.z[s]}, b[3] = {bx, by, path.z[s + 1]};
            d = t.radius + cylinder_clearance(a, b, t.x, t.y, t.radius, t.top);
        }
        if (d > t.outer) return false;
        if (d <= t.collision) {
            ++collisions;
            depth += t.collision - d;
            return stop_early;
        }
        band += t.outer - d;
        return false;
    };
    detail::for_each_near_pair(
        grid_, zones_.size(), path,
        [&](std::size_t t, const SegmentBox& b) { return far(zones_[t], b); },
        [&](std::size_t t, std::size_t s) { return pair(zones_[t], s); });
    violation += depth;
    if (collisions == 0) return {band, band};
    // Each collision counts the band's edge value (R + D + S) - (R + D) = S.
    return {infinity, band + double(collisions) * danger_distance_};
}

}  // namespace starling::path_planning
