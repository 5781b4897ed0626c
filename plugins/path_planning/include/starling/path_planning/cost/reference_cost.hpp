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

#include "starling/path_planning/cost/angles.hpp"
#include "starling/path_planning/cost/cost_model.hpp"
#include "starling/path_planning/cost/path_geometry.hpp"
#include "starling/path_planning/cost/threat_grid.hpp"
#include "starling/path_planning/scenario/path_model.hpp"

#include <memory>
#include <span>
#include <vector>

namespace starling::path_planning {

class ReferenceCost final : public CostModel {
  public:
    // With many threats they are looked up through a grid (threat_grid.hpp) unless the model's
    // threat_index is false (the linear scan: the same answers, for tests and benchmarks).
    explicit ReferenceCost(std::shared_ptr<const PathModel> model);

    std::unique_ptr<CostModel> clone() const override;
    // F1..F4, named as the safe mode's paper terms.
    const std::vector<TermName>& terms() const override;
    // x: the N decision points interleaved (x, y, height above ground), pixel units. The
    // weighted cost, +inf when infeasible; stops at the first infinite term.
    double evaluate(std::span<const double> x) const override;
    // Every term computed.
    void evaluate(std::span<const double> x, CostBreakdown& breakdown) const override;
    // The cost with collisions at the band's edge value (danger distance per threat and segment)
    // instead of +inf, and the violation: the summed depth, in pixels, of every segment's
    // reach into a threat's collision zone (R + drone size), plus any height below 0 m.
    // Equals evaluate() and 0 on a feasible path.
    ConstrainedCost evaluate_constrained(std::span<const double> x,
                                         CostOfInfeasible need) const override;

  private:
    struct ThreatBand {
        double x, y;
        double collision;  // R + drone size: closer is a collision
        double outer;      // R + drone size + danger distance: farther costs nothing
        double reach;      // outer, widened by far more than rounding: a safe rejection distance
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
    ThreatTally threat_cost(bool stop_at_collision) const;
    double smoothness_cost() const;
    // Both evaluate()s: breakdown null for the fast path. With `skippable` and a breakdown, an
    // infeasible path gets only its violation (total and relaxed total +inf, terms untouched).
    double evaluate(std::span<const double> x, CostBreakdown* breakdown,
                    CostOfInfeasible need) const;

    std::shared_ptr<const PathModel> model_;
    const Terrain* terrain_;
    std::vector<ThreatBand> threats_;
    double start_altitude_ = 0.0;
    double goal_altitude_ = 0.0;
    double altitude_middle_ = 0.0;
    // The path's points and segments (agl is not used: the public code adds heights directly).
    mutable PathGeometry path_;
    mutable std::vector<std::size_t> ground_index_;  // per waypoint, into the DEM
    detail::ThreatGrid grid_;                        // empty with few threats
    // Per segment: the nearest segment with a horizontal extent at or before / at or after it.
    mutable std::vector<int> previous_nonzero_, next_nonzero_;
    // The smoothness term's arc tangents, gathered to be taken in two calls on the vector
    // units: per interior point, whether its turn and its climb count, and the arguments and
    // results (one for a turn, two for a climb).
    // The public code's threshold for turns and changes of climb (reference_cost_settings()).
    static constexpr double threshold_degrees = 45.0;
    AngleThreshold angle_test_{threshold_degrees};
    mutable std::vector<AngleVerdict> turn_, climb_;
    mutable std::vector<double> turn_y_, turn_x_, turn_angle_, climb_y_, climb_x_, climb_angle_;
    mutable CostBreakdown scratch_;  // evaluate_constrained's
};

}  // namespace starling::path_planning
