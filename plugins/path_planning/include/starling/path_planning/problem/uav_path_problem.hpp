#pragma once
// The `uav-path` problem: a scenario seen as a starling::Problem.
//
// Decision vector: the N = n - 2 waypoints between start and goal, interleaved
// [x1, y1, z1, x2, y2, z2, ...], x and y in the mode's map units (reference: 1-based DEM pixels;
// safe: metres), z the height above the ground in metres. bounds(): the map for x and y,
// [h_min, h_max] for z. anchor(): start and goal, so chained encodings (spherical-chain) build
// the paper's search box. terms(): each cost term unweighted (F1..F4, then any the scenario
// adds), named by the cost model's one list (cost_model.hpp).
//
// Constraints: evaluate() is the mode's cost, +inf when the path is infeasible (the public
// code's death penalty). evaluate_constrained() gives the cost with each hard constraint at its
// boundary value and the violation (how deep the path reaches into collision zones, outside the
// height band or below the ground clearance; reference_cost.hpp and safe_cost.hpp), so the
// constraint rules can tell a nearly flyable path from a hopeless one. Under Deb's rules the
// run asks for the violation alone of an infeasible path (CostOfInfeasible::skippable): the soft
// terms are then left out.
//
// Initial distribution (initialization: problem): waypoint i of N lies at i / (N + 1) of the
// way along the straight start-goal line, moved by a uniform offset of up to `corridor` times
// the start-goal distance in x and in y (clamped to the map), at a height uniform in the band.

#include "starling/core/problem.hpp"
#include "starling/path_planning/cost/cost_model.hpp"
#include "starling/path_planning/scenario/path_model.hpp"

#include <nlohmann/json.hpp>

#include <optional>

namespace starling::path_planning {

// One point of a path as users read it.
struct PathPoint {
    double x = 0.0;
    double y = 0.0;
    double agl = 0.0;   // height above ground, metres
    double amsl = 0.0;  // absolute altitude, metres (as the mode computes it)
};

class UavPathProblem {
  public:
    // The cost model is chosen here, once, from the model's mode: no branch per evaluation.
    explicit UavPathProblem(std::shared_ptr<const PathModel> model,
                            double corridor = default_corridor);
    UavPathProblem(const UavPathProblem& other);
    UavPathProblem(UavPathProblem&&) = default;
    UavPathProblem& operator=(const UavPathProblem&) = delete;
    static constexpr double default_corridor = 0.1;

    std::string name() const { return "uav-path"; }
    std::size_t dimension() const { return 3 * model_->waypoints(); }
    const Bounds& bounds() const { return bounds_; }
    double evaluate(std::span<const double> x) const { return cost_->evaluate(x); }
    ConstrainedCost evaluate_constrained(std::span<const double> x,
                                         CostOfInfeasible need = CostOfInfeasible::needed) const {
        return cost_->evaluate_constrained(x, need);
    }
    void sample_initial(std::span<double> x, Random& rng) const;
    CostBreakdown breakdown(std::span<const double> x) const;
    Evaluation terms(std::span<const double> x) const;
    std::optional<ChainAnchor> anchor() const;
    nlohmann::json describe_solution(std::span<const double> x) const;
    nlohmann::json metadata() const;

    const PathModel& model() const { return *model_; }
    const CostModel& cost() const { return *cost_; }
    std::shared_ptr<const PathModel> shared_model() const { return model_; }
    // Start, the waypoints of x, goal.
    std::vector<PathPoint> path(std::span<const double> x) const;

  private:
    std::shared_ptr<const PathModel> model_;
    Bounds bounds_;
    double corridor_;
    std::unique_ptr<CostModel> cost_;  // one per problem copy: its scratch is per thread
};

// Builds the problem for a scenario file. mode: nullopt for the scenario's own; nodes: 0 for
// the scenario's own; registry: where the scenario's cost terms are found (null: the plugin's
// own terms only).
UavPathProblem make_uav_path_problem(const std::filesystem::path& scenario_file,
                                     std::optional<CostMode> mode = std::nullopt,
                                     std::size_t nodes = 0,
                                     double corridor = UavPathProblem::default_corridor,
                                     const Registry* registry = nullptr);

// A terrain grid of at most `limit` x `limit` samples for drawing, in the mode's map units.
nlohmann::json terrain_preview(const PathModel& model, std::size_t limit = 256);

}  // namespace starling::path_planning
