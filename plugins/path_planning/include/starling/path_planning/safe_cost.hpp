#pragma once
// The safe cost: the paper's equations (section 2) in metres, plus what a real flight needs and
// the public code skips:
//   F1  3D length of the path (absolute altitudes, bilinear ground);
//   F2  threat cost of eq. 2, with d the clearance to each threat's solid cylinder: a threat
//       with a top height can be overflown; closer than the drone size D is a collision (inf);
//   F3  eq. 3-4: |h - (h_min + h_max)/2| per waypoint, inf when h leaves [h_min, h_max]; also
//       inf when any point of a segment, sampled at the DEM's resolution, comes closer to the
//       ground than the ground clearance;
//   F4  eq. 9: a1 * turning angles + a2 * changes of climb angle, in degrees (angles at or below
//       the scenario's thresholds are free; the thresholds default to 0, the paper's form).
// A path is feasible when every term is finite. docs/cost-model.md justifies each choice.

#include "starling/constraints.hpp"
#include "starling/path_planning/cost_breakdown.hpp"
#include "starling/path_planning/path_model.hpp"
#include "starling/path_planning/threat_grid.hpp"

#include <memory>
#include <span>
#include <vector>

namespace starling::path_planning {

class SafeCost {
  public:
    // threat_index: with many threats, look them up through a grid (threat_grid.hpp); false
    // keeps the linear scan over every threat (the same answers, for tests and benchmarks).
    explicit SafeCost(std::shared_ptr<const PathModel> model, bool threat_index = true);

    // x: the N decision points interleaved (x, y, height above ground), metres.
    double evaluate(std::span<const double> x, CostBreakdown* breakdown = nullptr) const;
    // The cost with every hard constraint at its boundary value instead of +inf (a collision
    // counts the danger distance, a height outside the band its distance to the middle), and
    // the violation in metres: the summed depth of segments into collision zones (R + D), of
    // waypoints outside the height band, and of segments below the ground clearance (the worst
    // sample of each). Equals evaluate() and 0 on a feasible path.
    ConstrainedCost evaluate_constrained(std::span<const double> x) const;

    // The least clearance between the segment a-b (x, y, absolute altitude) and the threat's
    // solid cylinder (radius, from below the ground up to `top`): the paper's d - R.
    static double cylinder_clearance(const double a[3], const double b[3], double cx, double cy,
                                     double radius, double top);

  private:
    struct ThreatZone {
        double x, y, radius;
        double collision;  // R + D
        double outer;      // R + D + S
        double top;        // absolute altitude of the top; +inf without one
    };
    struct ThreatTally {
        double band = 0.0;  // (R + D + S) - d per pair within the band
        std::size_t collisions = 0;
        double depth = 0.0;  // summed (R + D) - d over the colliding pairs
    };
    bool segment_clears_ground(std::size_t s) const;
    // How far below the ground clearance the segment's lowest sample is (0 when it clears).
    double ground_shortfall(std::size_t s) const;
    bool samples_clear_ground(std::size_t s, std::size_t level, std::size_t first, std::size_t last,
                              double samples) const;
    ThreatTally threat_cost(std::size_t points, bool stop_at_collision) const;
    double smoothness_cost(std::size_t points) const;

    std::shared_ptr<const PathModel> model_;
    const Terrain* terrain_;
    std::vector<ThreatZone> threats_;
    double start_altitude_ = 0.0;
    double goal_altitude_ = 0.0;
    double sample_step_ = 1.0;
    mutable std::vector<double> px_, py_, pz_, agl_;
    mutable std::vector<double> sx_, sy_, sl_;
    detail::ThreatGrid grid_;  // empty with few threats (threat_grid.hpp)
};

}  // namespace starling::path_planning
