#include "starling/core/encodings/phase_angle.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace starling::encodings {

PhaseAngle::PhaseAngle(const EncodingContext& context)
    : decision_(context.decision_bounds),
      genotype_(Bounds::uniform(context.decision_bounds.size(), -std::numbers::pi / 2,
                                std::numbers::pi / 2)) {}

void PhaseAngle::decode(std::span<const double> g, std::span<double> x) const {
    for (std::size_t i = 0; i < g.size(); ++i) {
        const double lo = decision_.lower[Eigen::Index(i)];
        const double hi = decision_.upper[Eigen::Index(i)];
        // sin can overshoot 1 by an ulp nowhere, but rounding in the sum can: clamp to be exact.
        x[i] = std::clamp(0.5 * ((hi - lo) * std::sin(g[i]) + hi + lo), lo, hi);
    }
}

void PhaseAngle::encode(std::span<const double> x, std::span<double> g) const {
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double lo = decision_.lower[Eigen::Index(i)];
        const double hi = decision_.upper[Eigen::Index(i)];
        if (hi == lo) {
            g[i] = 0.0;
            continue;
        }
        const double s = std::clamp((2.0 * x[i] - hi - lo) / (hi - lo), -1.0, 1.0);
        g[i] = std::asin(s);
    }
}

}  // namespace starling::encodings
