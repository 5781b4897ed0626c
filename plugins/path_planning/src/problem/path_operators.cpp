#include "starling/path_planning/problem/path_operators.hpp"
#include "starling/core/vector_math.hpp"

#include "starling/core/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace starling::path_planning {

namespace {

using Point = Eigen::Vector3d;

// The waypoints of a cartesian path genotype, with start and goal around them.
struct PathPoints {
    std::vector<Point> points;  // start, waypoints..., goal
    std::size_t waypoints() const { return points.size() - 2; }
};

PathPoints read_path(std::span<const double> genotype, const VariationContext& context,
                     const std::string& name) {
    if (context.encoding != "cartesian")
        throw Error(
            fmt::format("operator '{}' mutates waypoints and needs the cartesian encoding; "
                        "this run uses '{}'",
                        name, context.encoding));
    if (!context.anchor || context.anchor->point_dimension != 3 ||
        context.anchor->origin.size() != 3 || context.anchor->target.size() != 3)
        throw Error(
            fmt::format("operator '{}' needs a path problem (start and goal in 3D, such "
                        "as uav-path)",
                        name));
    if (genotype.size() % 3 != 0 || genotype.empty())
        throw Error(
            fmt::format("operator '{}': a genotype of {} values is not a list of 3D "
                        "waypoints",
                        name, genotype.size()));
    PathPoints path;
    path.points.push_back(context.anchor->origin);
    for (std::size_t i = 0; i < genotype.size(); i += 3)
        path.points.emplace_back(genotype[i], genotype[i + 1], genotype[i + 2]);
    path.points.push_back(context.anchor->target);
    return path;
}

void write_path(const PathPoints& path, std::span<double> genotype,
                const VariationContext& context) {
    for (std::size_t k = 0; k < path.waypoints(); ++k)
        for (std::size_t d = 0; d < 3; ++d)
            genotype[3 * k + d] = path.points[k + 1][Eigen::Index(d)];
    context.genotype_bounds.clamp(genotype);
}

double distance_to_segment(const Point& p, const Point& a, const Point& b) {
    const Point ab = b - a;
    const double squared = ab.squaredNorm();
    const double t = squared > 0.0 ? std::clamp((p - a).dot(ab) / squared, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}

}  // namespace

void PathDeleteNode::apply(std::span<double> genotype, const VariationContext& context,
                           Random& random) const {
    PathPoints path = read_path(genotype, context, name());
    const std::size_t k = 1 + std::size_t(random.below(path.waypoints()));
    path.points[k] = 0.5 * (path.points[k - 1] + path.points[k + 1]);
    write_path(path, genotype, context);
}

void PathMergeNodes::apply(std::span<double> genotype, const VariationContext& context,
                           Random& random) const {
    PathPoints path = read_path(genotype, context, name());
    if (path.waypoints() < 2) return;  // nothing to merge
    const std::size_t k = 1 + std::size_t(random.below(path.waypoints() - 1));
    const Point merged = 0.5 * (path.points[k] + path.points[k + 1]);
    path.points[k] = merged;
    path.points[k + 1] = 0.5 * (merged + path.points[k + 2]);
    write_path(path, genotype, context);
}

void PathAddNode::apply(std::span<double> genotype, const VariationContext& context,
                        Random& random) const {
    PathPoints path = read_path(genotype, context, name());
    std::vector<Point>& p = path.points;
    // Free a slot: the waypoint the path needs least.
    std::size_t redundant = 1;
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t k = 1; k + 1 < p.size(); ++k) {
        const double d = distance_to_segment(p[k], p[k - 1], p[k + 1]);
        if (d < least) {
            least = d;
            redundant = k;
        }
    }
    p.erase(p.begin() + std::ptrdiff_t(redundant));
    // Insert a new waypoint in a random segment of what is left.
    const std::size_t segment = std::size_t(random.below(p.size() - 1));
    const Point& a = p[segment];
    const Point& b = p[segment + 1];
    const double t = random.uniform();
    Point fresh = a + t * (b - a);
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double horizontal = std::hypot(dx, dy);
    double side_x, side_y;
    if (horizontal > 0.0) {
        side_x = -dy / horizontal;
        side_y = dx / horizontal;
    } else {
        const double angle = random.uniform(0.0, 2.0 * std::numbers::pi);
        side_x = vector_math::cos(angle);
        side_y = vector_math::sin(angle);
    }
    const double sideways = random.uniform(-1.0, 1.0) * spread_ * horizontal;
    fresh[0] += sideways * side_x;
    fresh[1] += sideways * side_y;
    const auto z = Eigen::Index(3 * segment + 2);  // the new node is waypoint `segment`
    const double z_range = context.genotype_bounds.upper[z] - context.genotype_bounds.lower[z];
    fresh[2] += random.uniform(-1.0, 1.0) * spread_ * z_range;
    p.insert(p.begin() + std::ptrdiff_t(segment + 1), fresh);
    write_path(path, genotype, context);
}

void register_path_operators(Registry& registry) {
    registry.add(OperatorEntry{
        {"path-delete-node",
         "GA path mutation (Roberge et al. 2013): a random waypoint moves to the midpoint of its "
         "neighbours; cartesian encoding",
         {}},
        [](const ParameterSet&) { return std::make_shared<const PathDeleteNode>(); }});
    registry.add(OperatorEntry{
        {"path-merge-nodes",
         "GA path mutation (Roberge et al. 2013): two consecutive waypoints merge at their "
         "midpoint; cartesian encoding",
         {}},
        [](const ParameterSet&) { return std::make_shared<const PathMergeNodes>(); }});
    registry.add(OperatorEntry{
        {"path-add-node",
         "GA path mutation (Roberge et al. 2013): the most redundant waypoint is re-inserted at "
         "a random point of a random segment; cartesian encoding",
         {real_parameter("spread", 0.5, 0.0, 10.0,
                         "largest offset of the new waypoint: sideways as a fraction of its "
                         "segment's horizontal length, vertically of the z range")}},
        [](const ParameterSet& p) {
            return std::make_shared<const PathAddNode>(p.real("spread"));
        }});
}

}  // namespace starling::path_planning
