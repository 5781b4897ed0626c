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
//
// Two options, both off by default (one vector, two turns for the last angle):
// - block_size b: the decision vector is cut into blocks of b coordinates (the last block takes
//   what is left), each its own spherical vector (r, theta_1 .. theta_{b-1}) about its part of
//   the centre, with r_max half the diagonal of its part of the box (or `radius`). In one vector
//   theta_1 scales every coordinate after the first (x_i carries sin(theta_1) ...
//   sin(theta_{i-1})), so a move of an early angle moves the whole point, and the sensitivity of
//   x_i to its angles falls along the vector; in blocks an angle moves its block only. b = 2 is
//   polar coordinates, (r, phi) per pair, and has no poles; b = 1 is cartesian. A block of one
//   coordinate is (r) with r in [-r_max, r_max].
// - azimuth: periodic: the last angle of each block spans one turn [-pi, pi] and is declared
//   periodic (periodic_coordinates(); see spherical_chain.hpp).
// - length: to-box-edge: r in [0, 1] (a one-coordinate block: [-1, 1]) is the fraction of the
//   way from the centre to the edge of the block's box in the vector's direction, so nothing is
//   clamped and no two genotypes of one direction decode to the same point (spherical_chain.hpp).

#include "starling/core/encoding.hpp"

#include <optional>
#include <vector>

namespace starling::encodings {

class Hyperspherical {
  public:
    struct Options {
        std::optional<Vector> centre;
        std::optional<double> radius;
        std::size_t block_size = 0;  // 0: one vector of the problem's dimension
        bool periodic_azimuth = false;
        bool length_to_box_edge = false;
    };
    Hyperspherical(const EncodingContext& context, const Options& options);

    std::string name() const { return "hyperspherical"; }
    const Bounds& genotype_bounds() const { return genotype_; }
    std::size_t decision_dimension() const { return decision_.size(); }
    const Vector& centre() const { return centre_; }
    std::size_t block_size() const { return block_; }
    const std::vector<std::size_t>& periodic_coordinates() const { return periodic_; }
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
    std::size_t block_ = 0;  // coordinates per block (the problem's dimension for one vector)
    std::vector<std::size_t> periodic_;
    bool to_box_edge_ = false;

    void decode_block(std::span<const double> g, std::span<double> x, std::size_t offset) const;
    void encode_block(std::span<const double> x, std::span<double> g, std::size_t offset) const;
};

}  // namespace starling::encodings
