#pragma once
// spherical-chain (SPSO's encoding): the decision vector is a sequence of N points of k
// coordinates (k = 3 for paths; 2 or 3 for a benchmark function whose dimension is a multiple
// of k). Point j is point j-1 plus a spherical step; point 0 is the chain's origin.
//
// Genotype layout, per point: k = 3: (r, psi, phi); k = 2: (r, phi). r is the step length, psi
// the elevation above the horizontal plane, phi the azimuth.
//
// Step, "standard" convention (azimuth from +x towards +y):
//   dx = r cos(psi) cos(phi),  dy = r cos(psi) sin(phi),  dz = r sin(psi)
// "reference" convention, as in the paper's public code (azimuth from +y towards +x):
//   dx = r cos(psi) sin(phi),  dy = r cos(psi) cos(phi),  dz = r sin(psi)
// In both, the centre of the azimuth range is phi0 = atan2(target_y - origin_y, target_x -
// origin_x). Under "reference" that centre is mirrored about the 45 degree line (as the public
// code does); under "standard" it points at the target.
//
// Search box. Anchored (the problem has a start and goal): r in [0, step_factor |goal-start| / N],
// psi in [-elevation_limit, elevation_limit], phi in [phi0 - azimuth_limit, phi0 + azimuth_limit];
// defaults step_factor 2, limits pi/4: the paper's box. Free (no anchor): origin = the centre of
// the point box, r in [0, free_step x the diagonal of the point box] (free_step 0.5 by default:
// half the diagonal), psi in [-pi/2, pi/2], phi in [-2 pi, 2 pi] (two turns, so that no direction
// lies on the edge of the box) unless limits are given. With half the diagonal, two consecutive
// points farther apart than that cannot both be reached (the shifted 30-dimensional sphere of
// benchmark-functions.yaml has such a pair: the chain ends at error 9.911); free_step 1 reaches
// every decision vector in the box.
//
// Repair ("clamp-chain"): each coordinate is clamped to the problem's bounds as soon as it is
// computed, and the next point is built from the clamped point. This is the public code's rule.
//
// Two options for decision vectors that are not paths (benchmark functions), both off by default
// so that paths decode exactly as in the paper:
// - chain_length L: the chain is cut into chains of L points, each starting again at the origin
//   (point j is built from point j-1 unless j is a multiple of L, then from the origin). With
//   L = 1 every point is one spherical step from the origin, so a step moves its own k
//   coordinates and nothing else: a separable function stays separable block by block. With the
//   whole chain (L = 0) point j is the sum of j+1 steps, and a change of step 0 moves every point.
// - azimuth: periodic: the azimuth spans exactly one turn [phi0 - pi, phi0 + pi] and is declared
//   periodic (periodic_coordinates()): an optimizer that honours periodic coordinates (spso-plus)
//   wraps it round the circle instead of clamping it at an edge. The default "interval" keeps a
//   bounded interval (the paper's +-pi/4 anchored, two turns free), which every optimizer clamps:
//   with one turn the clamped edge is a false optimum whenever the best direction lies near it,
//   with two turns each direction has two representatives (2^points copies of every optimum).
// - length: to-box-edge: the step length r in [0, 1] is the fraction of the way from the step's
//   start to the edge of the point's box in the step's direction, so every genotype decodes
//   inside the box and nothing is clamped. With the default "absolute" (r in [0, r_max]) a step
//   that leaves the box is clamped onto its face, and every genotype beyond the face decodes to
//   the same point: flat regions in which a swarm can stall with a coordinate on the face.

#include "starling/core/encoding.hpp"

#include <optional>
#include <vector>

namespace starling::encodings {

class SphericalChain {
  public:
    enum class Convention { standard, reference };
    struct Options {
        std::size_t point_dimension = 0;  // 0: the anchor's, else 3 (or 2 when D % 3 != 0)
        Convention convention = Convention::standard;
        double step_factor = 2.0;
        double free_step = 0.5;  // free chains: largest step = free_step x the point box's diagonal
        std::optional<double> elevation_limit;  // radians
        std::optional<double> azimuth_limit;    // radians
        std::size_t chain_length = 0;           // points per chain from the origin; 0: one chain
        bool periodic_azimuth = false;          // one turn, wrapped by optimizers that honour it
        bool length_to_box_edge = false;        // r: the fraction of the way to the box's edge
    };

    SphericalChain(const EncodingContext& context, const Options& options);

    std::string name() const { return "spherical-chain"; }
    const Bounds& genotype_bounds() const { return genotype_; }
    std::size_t decision_dimension() const { return decision_.size(); }
    std::size_t point_dimension() const { return k_; }
    std::size_t points() const { return points_; }
    const Vector& origin() const { return origin_; }
    double azimuth_centre() const { return phi0_; }
    std::size_t chain_length() const { return chain_length_; }
    // The genotype indices an optimizer may wrap (the azimuths under azimuth: periodic).
    const std::vector<std::size_t>& periodic_coordinates() const { return periodic_; }
    std::string repair_rule() const {
        return "clamp-chain: each coordinate is clamped to the problem's bounds as soon as it is "
               "computed; the next point is built from the clamped point";
    }
    void decode(std::span<const double> g, std::span<double> x) const;
    // Inverse of decode for a decision vector inside the box (steps outside the genotype box
    // are clamped into it, so encode(decode(g)) == g only when no clamping happened).
    void encode(std::span<const double> x, std::span<double> g) const;

  private:
    Bounds decision_;
    Bounds genotype_;
    Vector origin_;
    std::size_t k_ = 3;
    std::size_t points_ = 0;
    Convention convention_ = Convention::standard;
    double phi0_ = 0.0;
    std::size_t chain_length_ = 0;  // 0: points_ (one chain)
    bool to_box_edge_ = false;
    std::vector<std::size_t> periodic_;
};

}  // namespace starling::encodings
