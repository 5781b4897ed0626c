#include "starling/core/encodings/hyperspherical.hpp"

#include "starling/core/error.hpp"
#include "starling/core/vector_math.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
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
    if (options.radius && !(*options.radius > 0.0))
        throw Error("hyperspherical: the radius must be positive");
    // 0, or a block at least as long as the vector, is one vector.
    block_ =
        options.block_size == 0 ? std::size_t(d) : std::min(options.block_size, std::size_t(d));
    // Two turns for the last angle by default, so that no direction lies on the edge of the box
    // (see the spherical chain); one turn, wrapped by the optimizer, when periodic.
    to_box_edge_ = options.length_to_box_edge;
    if (to_box_edge_ && options.radius)
        throw ConfigError(ConfigLocation{"", "radius"},
                          "hyperspherical: length: to-box-edge measures r as a fraction of the "
                          "way to the box's edge; radius must be 0 (unset)");
    const double azimuth_half_range = options.periodic_azimuth ? pi : 2 * pi;
    Vector lo(d), hi(d);
    for (Eigen::Index first = 0; first < d; first += Eigen::Index(block_)) {
        const Eigen::Index m = std::min(Eigen::Index(block_), d - first);
        const double radius =
            to_box_edge_ ? 1.0
                         : options.radius.value_or(0.5 * (decision_.upper.segment(first, m) -
                                                          decision_.lower.segment(first, m))
                                                             .norm());
        if (!(radius > 0.0)) throw Error("hyperspherical: the radius must be positive");
        if (m == 1) {
            lo[first] = -radius;
            hi[first] = radius;
            continue;
        }
        lo[first] = 0.0;
        hi[first] = radius;
        for (Eigen::Index i = 1; i < m - 1; ++i) {
            lo[first + i] = 0.0;
            hi[first + i] = pi;
        }
        lo[first + m - 1] = -azimuth_half_range;
        hi[first + m - 1] = azimuth_half_range;
        if (options.periodic_azimuth) periodic_.push_back(std::size_t(first + m - 1));
    }
    genotype_ = Bounds(lo, hi);
}

void Hyperspherical::decode(std::span<const double> g, std::span<double> x) const {
    for (std::size_t first = 0; first < x.size(); first += block_) {
        const std::size_t m = std::min(block_, x.size() - first);
        decode_block(g.subspan(first, m), x.subspan(first, m), first);
    }
    decision_.clamp(x);
}

void Hyperspherical::decode_block(std::span<const double> g, std::span<double> x,
                                  std::size_t offset) const {
    const std::size_t d = x.size();
    const double* centre = centre_.data() + offset;
    const double* lo = decision_.lower.data() + offset;
    const double* hi = decision_.upper.data() + offset;
    if (d == 1) {
        x[0] = to_box_edge_
                   ? centre[0] + g[0] * (g[0] > 0.0 ? hi[0] - centre[0] : centre[0] - lo[0])
                   : centre[0] + g[0];
        return;
    }
    // To the box's edge: the unit direction first (r = 1 about 0), then the way along it.
    const double r = to_box_edge_ ? 1.0 : g[0];
    auto about = [&](std::size_t i) { return to_box_edge_ ? 0.0 : centre[i]; };
    double sines = 1.0;  // product of sin(theta_1) .. sin(theta_{i-1})
    // The angles' sines and cosines a block at a time on the vector units (vector_math.hpp).
    constexpr std::size_t chunk = 32;
    std::array<double, chunk> sin_theta, cos_theta;
    for (std::size_t first = 0; first + 1 < d; first += chunk) {
        const std::size_t count = std::min(chunk, d - 1 - first);
        vector_math::sincos(g.subspan(first + 1, count), std::span(sin_theta.data(), count),
                            std::span(cos_theta.data(), count));
        for (std::size_t j = 0; j < count; ++j) {
            const std::size_t i = first + j;
            x[i] = about(i) + r * sines * cos_theta[j];
            sines *= sin_theta[j];
        }
    }
    x[d - 1] = about(d - 1) + r * sines;
    if (!to_box_edge_) return;
    double edge = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < d; ++i) {
        if (x[i] > 0.0)
            edge = std::min(edge, (hi[i] - centre[i]) / x[i]);
        else if (x[i] < 0.0)
            edge = std::min(edge, (lo[i] - centre[i]) / x[i]);
    }
    const double length = g[0] * (std::isfinite(edge) ? std::max(edge, 0.0) : 0.0);
    for (std::size_t i = 0; i < d; ++i)
        x[i] = centre[i] + length * x[i];
}

void Hyperspherical::encode(std::span<const double> x, std::span<double> g) const {
    for (std::size_t first = 0; first < x.size(); first += block_) {
        const std::size_t m = std::min(block_, x.size() - first);
        encode_block(x.subspan(first, m), g.subspan(first, m), first);
    }
    genotype_.clamp(g);
}

void Hyperspherical::encode_block(std::span<const double> x, std::span<double> g,
                                  std::size_t offset) const {
    const std::size_t d = x.size();
    const double* lo = decision_.lower.data() + offset;
    const double* hi = decision_.upper.data() + offset;
    if (d == 1) {
        const double c = centre_[Eigen::Index(offset)];
        const double v = x[0] - c;
        const double way = v > 0.0 ? hi[0] - c : c - lo[0];
        g[0] = to_box_edge_ ? (way > 0.0 ? v / way : 0.0) : v;
        return;
    }
    // The block's offsets from the centre in a buffer aligned as a Vector's, so that the norms
    // below sum in the order they did in a Vector (the same bits), and nothing is allocated for
    // a block of up to 32 coordinates (encode() runs once per evaluation in spso-plus's
    // polish_space: decision).
    constexpr std::size_t on_stack = 32;
    alignas(EIGEN_MAX_ALIGN_BYTES) std::array<double, on_stack> buffer;
    Vector longer;
    if (d > on_stack) longer.resize(Eigen::Index(d));
    Eigen::Map<Vector, Eigen::AlignedMax> v(d > on_stack ? longer.data() : buffer.data(),
                                            Eigen::Index(d));
    for (std::size_t i = 0; i < d; ++i)
        v[Eigen::Index(i)] = x[i] - centre_[Eigen::Index(offset + i)];
    g[0] = v.norm();
    if (to_box_edge_ && g[0] > 0.0) {
        double edge = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < d; ++i) {
            const double u = v[Eigen::Index(i)] / g[0];
            const double c = centre_[Eigen::Index(offset + i)];
            if (u > 0.0)
                edge = std::min(edge, (hi[i] - c) / u);
            else if (u < 0.0)
                edge = std::min(edge, (lo[i] - c) / u);
        }
        g[0] = std::isfinite(edge) && edge > 0.0 ? g[0] / edge : 0.0;
    }
    // theta_i = atan2(|v_{i+1..D}|, v_i) for i < D-1; the last angle is atan2(v_D, v_{D-1}).
    for (std::size_t i = 0; i + 2 < d; ++i) {
        const double tail = v.tail(Eigen::Index(d - i - 1)).norm();
        g[i + 1] = vector_math::atan2(tail, v[Eigen::Index(i)]);
    }
    g[d - 1] = vector_math::atan2(v[Eigen::Index(d - 1)], v[Eigen::Index(d - 2)]);
}

}  // namespace starling::encodings
