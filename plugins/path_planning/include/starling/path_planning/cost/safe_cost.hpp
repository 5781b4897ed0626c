#pragma once
// The safe cost: the paper's equations (section 2) in metres, plus what a real flight needs and
// the public code skips, as a weighted sum of cost terms (path_path_cost_term.hpp) over one path
// geometry:
//   F1 length      3D length of the path (absolute altitudes, bilinear ground);
//   F2 threats     eq. 2, with d the clearance to each threat's solid cylinder (a threat with a
//                  top can be overflown); closer than the drone size is a collision (+inf);
//   F3 altitude    eq. 3-4, |h - (h_min + h_max)/2| per waypoint, +inf when h leaves the band
//                  or a segment, sampled at the DEM's resolution, comes closer to the ground
//                  than the ground clearance;
//   F4 smoothness  eq. 9, turning angles and changes of climb angle, in degrees;
// then any term the scenario adds (no-fly zones, a plugin's). A path is feasible when every
// term is finite. docs/cost-model.md justifies each choice.

#include "starling/path_planning/cost/cost_model.hpp"
#include "starling/path_planning/cost/path_cost_term.hpp"
#include "starling/path_planning/cost/path_geometry.hpp"
#include "starling/path_planning/scenario/path_model.hpp"

#include <memory>
#include <span>
#include <vector>

namespace starling::path_planning {

class SafeCost final : public CostModel {
  public:
    // Evaluates model->terms (resolve_cost_terms), each cloned for this object.
    explicit SafeCost(std::shared_ptr<const PathModel> model);
    SafeCost(const SafeCost& other);
    SafeCost& operator=(const SafeCost&) = delete;

    std::unique_ptr<CostModel> clone() const override;
    const std::vector<TermName>& terms() const override { return names_; }
    double evaluate(std::span<const double> x) const override;
    void evaluate(std::span<const double> x, CostBreakdown& breakdown) const override;
    ConstrainedCost evaluate_constrained(std::span<const double> x,
                                         CostOfInfeasible need) const override;

  private:
    struct Slot {
        std::unique_ptr<PathCostTerm> term;
        double weight;
    };
    // The plane part of the geometry; false when a waypoint is off the map or its height is not
    // finite (the path cannot be flown or even drawn).
    bool load_plane(std::span<const double> x) const;
    // Absolute altitudes from the bilinear ground, after load_plane.
    void load_altitudes() const;
    // load_altitudes() before the first term that reads them (PathCostTerm::reads_altitudes).
    void load_altitudes_for(const PathCostTerm& term, bool& loaded) const;
    // Every term into values_ in evaluation order (after load_plane), their violations summed;
    // feasible when every value is finite. With `skippable`, stops before the first soft term
    // once the violation is positive and returns false (the soft terms add nothing to it).
    bool evaluate_terms(CostOfInfeasible need, double& violation, bool& feasible) const;
    double weighted_sum(bool relaxed) const;

    std::shared_ptr<const PathModel> model_;
    const Terrain* terrain_;
    std::vector<Slot> slots_;         // in the model's order: the order of terms()
    std::vector<std::size_t> order_;  // evaluation order: hard terms first
    std::vector<TermName> names_;
    double start_altitude_ = 0.0;
    double goal_altitude_ = 0.0;
    mutable PathGeometry path_;
    mutable std::vector<TermValue> values_;  // per slot, this evaluation's
};

}  // namespace starling::path_planning
