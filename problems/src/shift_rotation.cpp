#include "starling/problems/shift_rotation.hpp"

#include "starling/core/error.hpp"
#include "starling/core/random.hpp"

#include <fmt/format.h>

#include <cmath>

namespace starling::problems {

namespace {

// Shift and rotation draw from different streams, so equal seeds give unrelated draws.
Random stream(std::string_view purpose, std::uint64_t seed) {
    return Random(splitmix64(seed ^ fnv1a64(purpose)));
}

}  // namespace

Vector random_optimum(const Bounds& box, std::uint64_t seed) {
    Random random = stream("shift", seed);
    Vector o(box.lower.size());
    for (Eigen::Index i = 0; i < o.size(); ++i)
        o[i] = box.lower[i] + (0.1 + 0.8 * random.uniform()) * (box.upper[i] - box.lower[i]);
    return o;
}

Matrix random_rotation(std::size_t dimension, std::uint64_t seed) {
    Random random = stream("rotation", seed);
    const auto n = Eigen::Index(dimension);
    Matrix q(n, n);
    for (Eigen::Index j = 0; j < n; ++j)
        for (Eigen::Index i = 0; i < n; ++i)
            q(i, j) = random.normal();

    // Modified Gram-Schmidt, each column orthogonalised twice ("twice is enough"): plain loops,
    // so the result depends only on the normals drawn.
    for (Eigen::Index j = 0; j < n; ++j) {
        for (int pass = 0; pass < 2; ++pass) {
            for (Eigen::Index k = 0; k < j; ++k) {
                double dot = 0.0;
                for (Eigen::Index i = 0; i < n; ++i)
                    dot += q(i, k) * q(i, j);
                for (Eigen::Index i = 0; i < n; ++i)
                    q(i, j) -= dot * q(i, k);
            }
        }
        double norm2 = 0.0;
        for (Eigen::Index i = 0; i < n; ++i)
            norm2 += q(i, j) * q(i, j);
        // A Gaussian matrix is singular with probability 0; a zero column would mean a broken
        // random source, not bad luck.
        if (!(norm2 > 0.0)) throw Error("random_rotation: degenerate Gaussian matrix");
        const double inverse_norm = 1.0 / std::sqrt(norm2);
        for (Eigen::Index i = 0; i < n; ++i)
            q(i, j) *= inverse_norm;
    }
    return q;
}

ShiftRotation::ShiftRotation(Vector native_optimum, std::optional<Vector> optimum,
                             std::optional<Matrix> rotation)
    : native_optimum_(std::move(native_optimum)),
      optimum_(optimum ? std::move(*optimum) : native_optimum_),
      shifted_(optimum.has_value()) {
    const Eigen::Index n = native_optimum_.size();
    if (optimum_.size() != n)
        throw Error(fmt::format("shift: the optimum has {} values for a function of dimension {}",
                                optimum_.size(), n));
    if (rotation) {
        if (rotation->rows() != n || rotation->cols() != n)
            throw Error(fmt::format("rotation: a {} x {} matrix for a function of dimension {}",
                                    rotation->rows(), rotation->cols(), n));
        rotation_ = std::make_shared<const Matrix>(std::move(*rotation));
    }
    difference_.resize(n);
    z_.resize(n);
}

std::span<const double> ShiftRotation::apply(std::span<const double> x) const {
    const Eigen::Map<const Vector> point(x.data(), Eigen::Index(x.size()));
    if (rotation_) {
        difference_ = point - optimum_;
        z_.noalias() = *rotation_ * difference_;
        z_ += native_optimum_;
    } else {
        z_ = (point - optimum_) + native_optimum_;
    }
    return as_span(z_);
}

}  // namespace starling::problems
