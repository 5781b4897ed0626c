#pragma once
// The public MATLAB code's cost (MyCost.m with DistP2S.m), reproduced to the last bit that
// matters: pixel units for x and y, metres for heights, ground from the nearest pixel
// H(round(y), round(x)) in float32 with the altitude sum in float32, weights 5 1 10 1, drone
// size 1 and danger distance 10 (pixels), 45 degree turning and climbing thresholds, and its
// rules for zero-length segments. docs/cost-model.md lists every detail.
//
// Speed: no allocation per evaluation (scratch is mutable, so one object serves one thread),
// threats far from a segment are rejected by its bounding box (with many threats, a uniform
// grid finds the few near each segment: threat_grid.hpp), and the 45 degree tests are
// made on cross and dot products; an angle is computed only when it is added to the cost (or
// when the test is too close to call, so the decision is the public code's).

#include "starling/constraints.hpp"
#include "starling/path_planning/cost_breakdown.hpp"
#include "starling/path_planning/path_model.hpp"
#include "starling/path_planning/threat_grid.hpp"

#include <memory>
#include <span>
#include <vector>

namespace starling::path_planning {

class ReferenceCost {
  public:
    // threat_index: with many threats, look them up through a grid (threat_grid.hpp); false
    // keeps the linear scan over every threat (the same answers, for tests and benchmarks).
    explicit ReferenceCost(std::shared_ptr<const PathModel> model, bool threat_index = true);

    // x: the N decision points interleaved (x, y, height above ground), pixel units. Returns the
    // weighted cost, +inf when infeasible. Without a breakdown it stops at the first infinite
    // term; with one, every term is computed.
    double evaluate(std::span<const double> x, CostBreakdown* breakdown = nullptr) const;
    // The cost with collisions at the band's edge value (danger distance per threat and segment)
    // instead of +inf, and the violation: the summed depth, in pixels, of every segment's
    // reach into a threat's collision zone (R + drone size), plus any height below 0 m.
    // Equals evaluate() and 0 on a feasible path.
    ConstrainedCost evaluate_constrained(std::span<const double> x) const;

  private:
    struct ThreatBand {
        double x, y;
        double collision;  // R + drone size: closer is a collision
        double outer;      // R + drone size + danger distance: farther costs nothing
        double reach;      // outer, widened by far more than rounding: a safe rejection distance
    };
    struct Box {
        double x_min, x_max, y_min, y_max;
    };
    struct ThreatTally {
        double band = 0.0;  // the public code's finite part: (R + D + S) - d per pair
        std::size_t collisions = 0;
        double depth = 0.0;  // summed (R + D) - d over the colliding pairs
    };
    // Fills the path's x and y, its segments and each waypoint's DEM index; false when a
    // waypoint is off the grid.
    bool load_plane(std::span<const double> x) const;
    // Fills the absolute altitudes (after load_plane) and the altitude terms.
    void load_heights(std::span<const double> x, double& altitude_cost, double& below_ground) const;
    ThreatTally threat_cost(std::size_t points, bool stop_at_collision) const;
    double smoothness_cost(std::size_t points) const;

    std::shared_ptr<const PathModel> model_;
    const Terrain* terrain_;
    std::vector<ThreatBand> threats_;
    double start_altitude_ = 0.0;
    double goal_altitude_ = 0.0;
    double altitude_middle_ = 0.0;
    // Per path point (start, waypoints, goal): x, y, absolute altitude.
    mutable std::vector<double> px_, py_, pz_;
    // Per segment: horizontal components and length; nearest non-zero segment before/after.
    mutable std::vector<double> sx_, sy_, sl_;
    mutable std::vector<Box> box_;
    mutable std::vector<std::size_t> ground_index_;  // per waypoint, into the DEM
    detail::ThreatGrid grid_;                        // empty with few threats
    mutable std::vector<int> previous_nonzero_, next_nonzero_;
};

}  // namespace starling::path_planning
