#pragma once
// The geometry of one candidate path, computed once per evaluation and read by every cost term:
// the points (start, the N waypoints, goal), their heights, and each segment's horizontal
// extent, length and bounding box. It is scratch space owned by one cost object (one per thread):
// sized when the cost is built, refilled by each evaluation, never reallocated.

#include <array>
#include <cstddef>
#include <span>
#include <vector>

namespace starling::path_planning {

struct SegmentBox {
    double x_min, x_max, y_min, y_max;
};

struct PathGeometry {
    // Per point: x and y in the mode's map units, absolute altitude (metres) and height above
    // the ground (metres). z is filled by the cost mode's own ground lookup, after the plane.
    std::vector<double> x, y, z, agl;
    // Per segment s, from point s to point s + 1: the horizontal components, the horizontal
    // length and the bounding box of its plane projection.
    std::vector<double> dx, dy, horizontal;
    std::vector<SegmentBox> box;
    // The bounding box of each group of segments_per_group consecutive segments (the last group
    // may be shorter): a threat farther than its reach from a group's box is farther from each
    // of its segments, so the threat costs test groups before segments.
    static constexpr std::size_t segments_per_group = 4;
    std::vector<SegmentBox> group_box;

    PathGeometry() = default;
    explicit PathGeometry(std::size_t points);

    std::size_t points() const { return x.size(); }
    std::size_t segments() const { return dx.size(); }
    std::size_t groups() const { return group_box.size(); }

    // Fills the plane part (x, y, agl, segments, boxes) from start, the interleaved decision
    // vector [x1, y1, h1, x2, ...] and goal (each end as x, y, height above ground). z is left to
    // the caller.
    void load_plane(const std::array<double, 3>& start, std::span<const double> waypoints,
                    const std::array<double, 3>& goal);
};

}  // namespace starling::path_planning
