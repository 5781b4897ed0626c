#pragma once
// Moving and turning a benchmark function: the problem evaluates f(z) with
//   z = x* + R (x - o)
// where x* is the function's own optimum, o the optimum's new location (the shift) and R an
// orthogonal matrix (the rotation). At x = o, z = x* exactly, so f* is kept and moves to o; R
// turns the landscape about the optimum, so separable functions stop being separable.
//
// Both are drawn from seeds, never from a run's random source: a problem instance is the same
// for every run, algorithm and platform that names the same seeds.
//   random shift:    o_i = lower_i + (0.1 + 0.8 u_i) (upper_i - lower_i), u_i uniform in [0, 1),
//                    i = 1..D in order, from starling::Random(splitmix64(seed ^ fnv1a64("shift")))
//                    (the central 80% of the box: an encoding centred on the box gets no free
//                    advantage, and the optimum stays inside the box for every function).
//   random rotation: a D x D matrix of standard normals, filled column by column, from
//                    starling::Random(splitmix64(seed ^ fnv1a64("rotation"))), orthonormalised
//                    by Gram-Schmidt (each column twice against the previous ones, for
//                    orthogonality to rounding). Gram-Schmidt is QR with a positive diagonal in
//                    R, i.e. the sign fix that makes Q uniformly (Haar) distributed. It is our
//                    own loop, so the matrix depends on the normals only, not on a library's
//                    blocking.
//
// Threading: apply() writes into mutable scratch vectors, so one object is used by one thread
// at a time (as every problem, see starling/core/problem.hpp). The rotation matrix is shared, never
// copied, between copies.

#include "starling/core/types.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <span>

namespace starling::problems {

// Rotations are D x D dense: past this dimension the matrix (8 D^2 bytes) and its O(D^3)
// construction stop being reasonable.
inline constexpr std::size_t max_rotation_dimension = 1000;

// The optimum's new location for a seed: uniform in the central 80% of the box.
Vector random_optimum(const Bounds& box, std::uint64_t seed);
// A uniformly distributed orthogonal matrix for a seed.
Matrix random_rotation(std::size_t dimension, std::uint64_t seed);

class ShiftRotation {
  public:
    // The identity: z = x.
    ShiftRotation() = default;
    // z = native_optimum + R (x - optimum); a missing optimum means native_optimum (no shift),
    // a missing rotation means R = I. Sizes must agree (throws starling::Error otherwise).
    ShiftRotation(Vector native_optimum, std::optional<Vector> optimum,
                  std::optional<Matrix> rotation);

    bool is_identity() const { return !shifted_ && !rotation_; }
    bool is_shifted() const { return shifted_; }
    bool is_rotated() const { return rotation_ != nullptr; }
    // Where f* now is: o (or x* without a shift).
    const Vector& optimum() const { return optimum_; }
    const Vector& native_optimum() const { return native_optimum_; }
    const Matrix* rotation() const { return rotation_.get(); }

    // z for x, in scratch owned by this object (valid until the next call). Allocation-free.
    std::span<const double> apply(std::span<const double> x) const;

  private:
    Vector native_optimum_;
    Vector optimum_;
    bool shifted_ = false;
    std::shared_ptr<const Matrix> rotation_;
    mutable Vector difference_;  // x - o
    mutable Vector z_;
};

}  // namespace starling::problems
