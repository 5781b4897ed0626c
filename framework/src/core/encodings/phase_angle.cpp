#include "starling/core/encodings/phase_angle.hpp"

#include "starling/core/vector_math.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace starling::encodings {

PhaseAngle::PhaseAngle(const EncodingContext& context)
    : decision_(context.decision_bounds),
      genotype_(Bounds::uniform(context.decision_bounds.size(), -std::numbers::pi / 2,
                                std::numbers::pi / 2)) {}

void PhaseAngle::decode(std::span<const double> g, std::span<double> x) const {
    // The sines of a block at a time on the vector units (vector_math.hpp; the cosines come
    // along for free).
    constexpr std::size_t block = 32;
    std::array<double, block> sines, cosines;
    for (std::size_t first = 0; first < g.size(); first += block) {
        const std::size_t count = std::min(block, g.size() - first);
        vector_math::sincos(g.subspan(first, count), std::span(sines.data(), count),
                            std::span(cosines.data(), count));
        for (std::size_t j = 0; j < count; ++j) {
            const auto i = Eigen::Index(first + j);
            const double lo = decision_.lower[i], hi = decision_.upper[i];
            // sin never overshoots 1, but rounding in the sum can: clamp to be exact.
            x[first + j] = std::clamp(0.5 * ((hi - lo) * sines[j] + hi + lo), lo, hi);
        }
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
