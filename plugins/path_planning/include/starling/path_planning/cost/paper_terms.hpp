#pragma once
// The paper's four cost terms in the safe mode (section 2, in metres), each a PathCostTerm over the
// path geometry. Every safe cost starts with them, in this order: F1 length, F2 threats,
// F3 altitude, F4 smoothness. docs/cost-model.md justifies each choice.

#include "starling/path_planning/cost/angles.hpp"
#include "starling/path_planning/cost/path_cost_term.hpp"
#include "starling/path_planning/cost/threat_grid.hpp"
#include "starling/path_planning/scenario/path_model.hpp"

#include <vector>

namespace starling::path_planning {

// F1: the 3D length of the path (absolute altitudes).
class LengthTerm final : public CopyablePathCostTerm<LengthTerm> {
  public:
    TermValue evaluate(const PathGeometry& path, bool stop_early, double& violation) const override;
};

// F2, eq. 2: per threat and segment, (R + D + S) - d when the segment passes within the danger
// band, with d the clearance to the threat's solid cylinder (a threat with a top can be
// overflown); closer than R + D is a collision (+inf). Violation: the summed depth of segments
// into collision zones. Relaxed: a collision counts the band's edge value S.
class ThreatTerm final : public CopyablePathCostTerm<ThreatTerm> {
  public:
    explicit ThreatTerm(const PathModel& model);
    bool hard() const override { return true; }
    // Only a threat with a top is compared with the segments' altitudes.
    bool reads_altitudes() const override { return any_top_; }
    TermValue evaluate(const PathGeometry& path, bool stop_early, double& violation) const override;

    // The least clearance between the segment a-b (x, y, absolute altitude) and the threat's
    // solid cylinder (radius, from below the ground up to `top`): the paper's d - R.
    static double cylinder_clearance(const double a[3], const double b[3], double cx, double cy,
                                     double radius, double top);

  private:
    struct Zone {
        double x, y, radius;
        double collision;  // R + D
        double outer;      // R + D + S
        double top;        // absolute altitude of the top; +inf without one
    };
    std::vector<Zone> zones_;
    double danger_distance_;
    bool any_top_ = false;
    detail::ThreatGrid grid_;  // empty with few threats, or when the model asks for the scan
};

// F3, eq. 3-4: |h - (h_min + h_max)/2| per waypoint. +inf when a waypoint leaves the band
// [max(h_min, clearance), h_max] or a segment, sampled at the DEM's resolution, comes closer to
// the ground than the ground clearance. Violation: metres outside the band, then the worst
// shortfall below the clearance of each segment. Relaxed: the finite sum.
class AltitudeTerm final : public CopyablePathCostTerm<AltitudeTerm> {
  public:
    explicit AltitudeTerm(const PathModel& model);
    bool hard() const override { return true; }
    bool screen(const PathGeometry& path) const override;
    TermValue evaluate(const PathGeometry& path, bool stop_early, double& violation) const override;

  private:
    double out_of_band(const PathGeometry& path) const;
    bool segment_clears_ground(const PathGeometry& path, std::size_t s) const;
    bool samples_clear_ground(const PathGeometry& path, std::size_t s, std::size_t level,
                              std::size_t first, std::size_t last, double samples) const;
    // How far below the ground clearance the segment's lowest sample is (0 when it clears).
    double ground_shortfall(const PathGeometry& path, std::size_t s) const;

    std::shared_ptr<const Terrain> terrain_;
    double middle_, lowest_, highest_;
    double clearance_;
    double sample_step_;
};

// F4, eq. 9: a1 * turning angles + a2 * changes of climb angle, in degrees; angles at or below
// the scenario's thresholds are free (the thresholds default to 0, the paper's form).
class SmoothnessTerm final : public CopyablePathCostTerm<SmoothnessTerm> {
  public:
    explicit SmoothnessTerm(const PathModel& model);
    TermValue evaluate(const PathGeometry& path, bool stop_early, double& violation) const override;

  private:
    double turn_weight_, climb_weight_, turn_threshold_, climb_threshold_;
    AngleThreshold turn_test_, climb_test_;
    // Scratch of one cost object (terms are cloned per thread): the arguments and results of
    // the two batches of arc tangents, and which angles need them; sized at the first
    // evaluation.
    mutable std::vector<double> rise_, climb_, cross_, dot_, turn_, climb_y_, climb_x_,
        climb_angle_;
    mutable std::vector<std::size_t> turn_vertex_, climb_segment_;
    mutable std::vector<AngleVerdict> turn_verdict_, climb_verdict_;
    mutable std::vector<unsigned char> climb_needed_;
};

}  // namespace starling::path_planning
