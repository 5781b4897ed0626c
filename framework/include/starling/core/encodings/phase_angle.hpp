#pragma once
// phase-angle (theta-PSO, Wei et al. 2008 as given in the paper, eq. 17): each decision variable
// x_j in [lo_j, hi_j] is the image of an angle theta_j in [-pi/2, pi/2] under
//   x_j = 1/2 [ (hi_j - lo_j) sin(theta_j) + hi_j + lo_j ].
// The map is monotonic and onto, so every genotype in the box decodes inside the problem's box.

#include "starling/core/encoding.hpp"

namespace starling::encodings {

class PhaseAngle {
  public:
    explicit PhaseAngle(const EncodingContext& context);

    std::string name() const { return "phase-angle"; }
    const Bounds& genotype_bounds() const { return genotype_; }
    std::size_t decision_dimension() const { return decision_.size(); }
    std::string repair_rule() const {
        return "none needed: sin maps [-pi/2, pi/2] onto [lo, hi] exactly";
    }
    void decode(std::span<const double> g, std::span<double> x) const;
    // theta = asin((2x - hi - lo) / (hi - lo)); x is clamped into the box first.
    void encode(std::span<const double> x, std::span<double> g) const;

  private:
    Bounds decision_;
    Bounds genotype_;
};

}  // namespace starling::encodings
