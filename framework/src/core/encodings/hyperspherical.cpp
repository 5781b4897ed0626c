#include "starling/core/encodings/hyperspherical.hpp"

#include "starling/core/error.hpp"
#include "starling/core/vector_math.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace starling::encodings {

namespace {
constexpr double pi = std::numbers::pi;
}

Hyperspherical::Hyperspherical(const EncodingContext& context, const Options& options)
    : decision_(context.decision_bounds) {
    const auto d = Eigen::Index(decision_.size());
    if (d == 0) throw Error("hyperspherical: the problem has no variables");
    centre_ = options.centre.value_or((decision_.lower + decision_.upper) / 2.0);
    if (centre_.size() != d) throw Error("hyperspherical: centre has the wrong dimension");
    const double radius = options.radius.value_or(0.5 * (decision_.upper - decision_.lower).norm());
    if (!(radius > 0.0)) throw Error("hyperspherical: the radius must be positive");
    Vector lo(d), hi(d);
    if (d == 1) {
        lo[0] = -radius;
        hi[0] = radius;
    } else {
        lo[0] = 0.0;
        hi[0] = radius;
        for (Eigen::Index i = 1; i < d - 1; ++i) {
            lo[i] = 0.0;
            hi[i] = pi;
        }
        // Two turns for the last angle, so that no direction lies on the edge of the box (see
        // the spherical chain).
        lo[d - 1] = -2 * pi;
        hi[d - 1] = 2 * pi;
    }
    genotype_ = Bounds(lo, hi);
}

void Hyperspherical::decode(std::span<const double> g, std::span<double> x) const {
    const std::size_t d = x.size();
    if (d == 1) {
        x[0] = std::clamp(centre_[0] + g[0], decision_.lower[0], decision_.upper[0]);
        return;
    }
    const double r = g[0];
    double sines = 1.0;  // product of sin(theta_1) .. sin(theta_{i-1})
    // The angles' sines and cosines a block at a time on the vector units (vector_math.hpp).
    constexpr std::size_t block = 32;
    std::array<double, block> sin_theta, cos_theta;
    for (std::size_t first = 0; first + 1 < d; first += block) {
        const std::size_t count = std::min(block, d - 1 - first);
        vector_math::sincos(g.subspan(first + 1, count), std::span(sin_theta.data(), count),
                            std::span(cos_theta.data(), count));
        for (std::size_t j = 0; j < count; ++j) {
            const std::size_t i = first + j;
            x[i] = centre_[Eigen::Index(i)] + r * sines * cos_theta[j];
            sines *= sin_theta[j];
        }
    }
    x[d - 1] = centre_[Eigen::Index(d - 1)] + r * sines;
    decision_.clamp(x);
}

void Hyperspherical::encode(std::span<const double> x, std::span<double> g) const {
    const std::size_t d = x.size();
    if (d == 1) {
        g[0] = x[0] - centre_[0];
        genotype_.clamp(g);
        return;
    }
    Vector v(static_cast<Eigen::Index>(d));
    for (std::size_t i = 0; i < d; ++i)
        v[Eigen::Index(i)] = x[i] - centre_[Eigen::Index(i)];
    g[0] = v.norm();
    // theta_i = atan2(|v_{i+1..D}|, v_i) for i < D-1; the last angle is atan2(v_D, v_{D-1}).
    for (std::size_t i = 0; i + 2 < d; ++i) {
        const double tail = v.tail(Eigen::Index(d - i - 1)).norm();
        g[i + 1] = std::atan2(tail, v[Eigen::Index(i)]);
    }
    g[d - 1] = std::atan2(v[Eigen::Index(d - 1)], v[Eigen::Index(d - 2)]);
    genotype_.clamp(g);
}

}  // namespace starling::encodings
