#include "starling/core/encodings/spherical_chain.hpp"

#include "starling/core/error.hpp"
#include "starling/core/vector_math.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace starling::encodings {

namespace {
constexpr double pi = std::numbers::pi;

// How far from `start` the ray along the unit vector u leaves the box [lo, hi] (0 when start is
// on or beyond the face the ray heads for).
double distance_to_edge(const double* u, double* const* start, const double* lo, const double* hi,
                        std::size_t k) {
    double distance = std::numeric_limits<double>::infinity();
    for (std::size_t c = 0; c < k; ++c) {
        if (u[c] > 0.0)
            distance = std::min(distance, (hi[c] - *start[c]) / u[c]);
        else if (u[c] < 0.0)
            distance = std::min(distance, (lo[c] - *start[c]) / u[c]);
    }
    return std::isfinite(distance) ? std::max(distance, 0.0) : 0.0;
}

}  // namespace

SphericalChain::SphericalChain(const EncodingContext& context, const Options& options)
    : decision_(context.decision_bounds) {
    const std::size_t d = decision_.size();
    k_ = options.point_dimension;
    if (k_ == 0) k_ = context.anchor ? context.anchor->point_dimension : (d % 3 == 0 ? 3 : 2);
    if (k_ != 2 && k_ != 3)
        throw Error(fmt::format("spherical-chain: point_dimension must be 2 or 3, not {}", k_));
    if (d == 0 || d % k_ != 0)
        throw Error(fmt::format(
            "spherical-chain: the problem's dimension {} is not a multiple of point_dimension {}",
            d, k_));
    points_ = d / k_;
    // 0, or a length of at least the whole chain, is one chain (the paper's).
    chain_length_ = options.chain_length == 0 ? points_ : std::min(options.chain_length, points_);

    convention_ = options.convention;
    const auto K = Eigen::Index(k_);
    double max_step = 0.0;
    double elevation_limit = options.elevation_limit.value_or(pi / 2);
    // A free chain's azimuth spans two turns: with a single turn [-pi, pi], a step whose best
    // direction is near -pi/+pi sits on the edge of the box, where optimizers clamp it and get
    // stuck; with two turns every direction has an interior representative.
    double azimuth_limit = options.azimuth_limit.value_or(2 * pi);
    if (context.anchor) {
        const ChainAnchor& a = *context.anchor;
        if (std::size_t(a.origin.size()) != k_ || std::size_t(a.target.size()) != k_)
            throw Error("spherical-chain: the problem's anchor does not match point_dimension");
        origin_ = a.origin;
        const Vector delta = a.target - a.origin;
        max_step = options.step_factor * delta.norm() / double(points_);
        phi0_ = vector_math::atan2(delta[1], delta[0]);
        elevation_limit = options.elevation_limit.value_or(pi / 4);
        azimuth_limit = options.azimuth_limit.value_or(pi / 4);
    } else {
        // A free chain starts at the centre of the box of one point and may step anywhere.
        Vector lo = decision_.lower.head(K);
        Vector hi = decision_.upper.head(K);
        for (std::size_t p = 1; p < points_; ++p) {
            lo = lo.cwiseMin(decision_.lower.segment(Eigen::Index(p * k_), K));
            hi = hi.cwiseMax(decision_.upper.segment(Eigen::Index(p * k_), K));
        }
        origin_ = (lo + hi) / 2.0;
        max_step = options.free_step * (hi - lo).norm();
        phi0_ = 0.0;
    }
    if (options.periodic_azimuth) {
        // One turn about the centre of the range; the optimizer wraps it.
        if (options.azimuth_limit && *options.azimuth_limit != pi)
            throw ConfigError(ConfigLocation{"", "azimuth_limit"},
                              fmt::format("spherical-chain: a periodic azimuth spans one turn; "
                                          "azimuth_limit must be 0 (or pi), not {}",
                                          *options.azimuth_limit));
        azimuth_limit = pi;
    }
    to_box_edge_ = options.length_to_box_edge;
    if (to_box_edge_) max_step = 1.0;  // the whole way to the edge
    if (!(max_step > 0.0))
        throw Error("spherical-chain: the maximum step is zero (start equals goal, or a flat box)");

    Vector glo(static_cast<Eigen::Index>(d)), ghi(static_cast<Eigen::Index>(d));
    for (std::size_t p = 0; p < points_; ++p) {
        const auto base = Eigen::Index(p * k_);
        glo[base] = 0.0;
        ghi[base] = max_step;
        if (k_ == 3) {
            glo[base + 1] = -elevation_limit;
            ghi[base + 1] = elevation_limit;
        }
        glo[base + K - 1] = phi0_ - azimuth_limit;
        ghi[base + K - 1] = phi0_ + azimuth_limit;
        if (options.periodic_azimuth) periodic_.push_back(std::size_t(base + K - 1));
    }
    genotype_ = Bounds(glo, ghi);
}

void SphericalChain::decode(std::span<const double> g, std::span<double> x) const {
    const double* lo = decision_.lower.data();
    const double* hi = decision_.upper.data();
    const bool reference = convention_ == Convention::reference;
    // The sines and cosines of a block of points at once, on the machine's vector units (the
    // same bits on every machine, vector_math.hpp); then the chain is walked point by point.
    constexpr std::size_t block = 16;
    std::array<double, 2 * block> angles, sines, cosines;
    double px = origin_[0], py = origin_[1], pz = k_ == 3 ? origin_[2] : 0.0;
    std::size_t in_chain = 0;  // the point's place in its chain: a counter, not a division
    for (std::size_t first = 0; first < points_; first += block) {
        const std::size_t count = std::min(block, points_ - first);
        const std::size_t per_point = k_ - 1;  // the angles of a point follow its radius
        // Copied with the point dimension known: with it variable, GCC made the copy of each
        // point's angles a call to memcpy.
        if (k_ == 3)
            for (std::size_t p = 0; p < count; ++p) {
                angles[2 * p] = g[(first + p) * 3 + 1];
                angles[2 * p + 1] = g[(first + p) * 3 + 2];
            }
        else
            for (std::size_t p = 0; p < count; ++p)
                angles[p] = g[(first + p) * 2 + 1];
        const std::size_t n = count * per_point;
        vector_math::sincos(std::span(angles.data(), n), std::span(sines.data(), n),
                            std::span(cosines.data(), n));
        for (std::size_t p = 0; p < count; ++p) {
            const std::size_t i = (first + p) * k_;
            if (in_chain == 0) {  // a chain starts at the origin
                px = origin_[0];
                py = origin_[1];
                pz = k_ == 3 ? origin_[2] : 0.0;
            }
            if (++in_chain == chain_length_) in_chain = 0;
            const std::size_t azimuth = p * per_point + per_point - 1;
            const double sin_phi = sines[azimuth], cos_phi = cosines[azimuth];
            const double along_x = reference ? sin_phi : cos_phi;
            const double along_y = reference ? cos_phi : sin_phi;
            if (to_box_edge_) {
                // The unit direction, then the distance to the box's edge along it.
                const double cos_psi = k_ == 3 ? cosines[p * per_point] : 1.0;
                const double u[3] = {cos_psi * along_x, cos_psi * along_y,
                                     k_ == 3 ? sines[p * per_point] : 0.0};
                double* point[3] = {&px, &py, &pz};
                const double length = g[i] * distance_to_edge(u, point, lo + i, hi + i, k_);
                for (std::size_t c = 0; c < k_; ++c) {
                    *point[c] = std::clamp(*point[c] + length * u[c], lo[i + c], hi[i + c]);
                    x[i + c] = *point[c];
                }
            } else if (k_ == 3) {
                const double r = g[i];
                const double sin_psi = sines[p * per_point], cos_psi = cosines[p * per_point];
                const double horizontal = r * cos_psi;
                px = std::clamp(px + horizontal * along_x, lo[i], hi[i]);
                py = std::clamp(py + horizontal * along_y, lo[i + 1], hi[i + 1]);
                pz = std::clamp(pz + r * sin_psi, lo[i + 2], hi[i + 2]);
                x[i] = px;
                x[i + 1] = py;
                x[i + 2] = pz;
            } else {
                const double r = g[i];
                px = std::clamp(px + r * along_x, lo[i], hi[i]);
                py = std::clamp(py + r * along_y, lo[i + 1], hi[i + 1]);
                x[i] = px;
                x[i + 1] = py;
            }
        }
    }
}

void SphericalChain::encode(std::span<const double> x, std::span<double> g) const {
    // Points of at most 3 coordinates on the stack: encode() runs once per evaluation in
    // spso-plus's polish_space: decision, and allocates nothing.
    const bool reference = convention_ == Convention::reference;
    const auto K = Eigen::Index(k_);
    std::array<double, 3> previous{};
    for (std::size_t p = 0; p < points_; ++p) {
        const auto base = Eigen::Index(p * k_);
        if (p % chain_length_ == 0)
            for (std::size_t c = 0; c < k_; ++c)
                previous[c] = origin_[Eigen::Index(c)];
        std::array<double, 3> step{};
        for (std::size_t c = 0; c < k_; ++c)
            step[c] = x[std::size_t(base) + c] - previous[c];
        const double horizontal = std::hypot(step[0], step[1]);
        // The squares summed in order, as Eigen's norm() of the 2 or 3 coordinates did.
        double squares = step[0] * step[0] + step[1] * step[1];
        if (k_ == 3) squares += step[2] * step[2];
        const double r = std::sqrt(squares);
        double phi =
            reference ? vector_math::atan2(step[0], step[1]) : vector_math::atan2(step[1], step[0]);
        // Pick the turn of the azimuth nearest the range's centre.
        while (phi - phi0_ > pi)
            phi -= 2 * pi;
        while (phi - phi0_ < -pi)
            phi += 2 * pi;
        g[std::size_t(base)] = r;
        if (to_box_edge_ && r > 0.0) {
            double start[3] = {previous[0], previous[1], k_ == 3 ? previous[2] : 0.0};
            double* from[3] = {&start[0], &start[1], &start[2]};
            const double u[3] = {step[0] / r, step[1] / r, k_ == 3 ? step[2] / r : 0.0};
            const double edge = distance_to_edge(u, from, decision_.lower.data() + base,
                                                 decision_.upper.data() + base, k_);
            g[std::size_t(base)] = edge > 0.0 ? r / edge : 0.0;
        }
        if (k_ == 3) g[std::size_t(base) + 1] = vector_math::atan2(step[2], horizontal);
        g[std::size_t(base + K - 1)] = phi;
        for (std::size_t c = 0; c < k_; ++c)
            previous[c] = x[std::size_t(base) + c];
    }
    genotype_.clamp(g);
}

}  // namespace starling::encodings
