#pragma once
// hyperspherical: the whole D-dimensional decision vector is one vector (r, theta_1 ..
// theta_{D-1}) about a centre c:
//   x_1 = c_1 + r cos(theta_1)
//   x_i = c_i + r sin(theta_1) ... sin(theta_{i-1}) cos(theta_i)     (1 < i < D)
//   x_D = c_D + r sin(theta_1) ... sin(theta_{D-1})
// with theta_1 .. theta_{D-2} in [0, pi], theta_{D-1} in [-2 pi, 2 pi] (two turns, so no
// direction lies on the edge of the box), r in [0, r_max].
// The centre defaults to the centre of the problem's box, r_max to half its diagonal, so that
// every point of the box has a genotype. For D = 1 the genotype is (r) with r in [-r_max, r_max].
//
// Repair ("clamp"): a decoded point outside the box (the ball covers more than the box) is
// clamped to the box, coordinate by coordinate.

#include "starling/core/encoding.hpp"

#include <optional>

namespace starling::encodings {

class Hyperspherical {
  public:
    struct Options {
        std::optional<Vector> centre;
        std::optional<double> radius;
    };
    Hyperspherical(const EncodingContext& context, const Options& options);

    std::string name() const { return "hyperspherical"; }
    const Bounds& genotype_bounds() const { return genotype_; }
    std::size_t decision_dimension() const { return decision_.size(); }
    const Vector& centre() const { return centre_; }
    std::string repair_rule() const {
        return "clamp: a decoded point outside the problem's box is clamped to it, coordinate by "
               "coordinate";
    }
    void decode(std::span<const double> g, std::span<double> x) const;
    void encode(std::span<const double> x, std::span<double> g) const;

  private:
    Bounds decision_;
    Bounds genotype_;
    Vector centre_;
};

}  // namespace starling::encodings
