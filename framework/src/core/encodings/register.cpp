#include "starling/core/encodings/register.hpp"

#include "starling/core/encodings/cartesian.hpp"
#include "starling/core/encodings/hyperspherical.hpp"
#include "starling/core/encodings/phase_angle.hpp"
#include "starling/core/encodings/spherical_chain.hpp"

#include <numbers>

namespace starling::encodings {

namespace {

SphericalChain::Options chain_options(const ParameterSet& p, const EncodingContext& context) {
    SphericalChain::Options o;
    o.point_dimension = std::size_t(p.integer("point_dimension"));
    const std::string& convention = p.text("convention");
    const std::string wanted =
        convention == "auto" && context.anchor ? context.anchor->azimuth_convention : convention;
    o.convention = wanted == "reference" ? SphericalChain::Convention::reference
                                         : SphericalChain::Convention::standard;
    o.step_factor = p.real("step_factor");
    o.free_step = p.real("free_step");
    if (p.real("elevation_limit") > 0) o.elevation_limit = p.real("elevation_limit");
    if (p.real("azimuth_limit") > 0) o.azimuth_limit = p.real("azimuth_limit");
    o.chain_length = std::size_t(p.integer("chain_length"));
    o.periodic_azimuth = p.text("azimuth") == "periodic";
    o.length_to_box_edge = p.text("length") == "to-box-edge";
    return o;
}

}  // namespace

void register_components(Registry& registry) {
    registry.add(EncodingEntry{
        {"cartesian", "the genotype is the decision vector (identity)", {}},
        [](const ParameterSet&, const EncodingContext& c) { return AnyEncoding(Cartesian(c)); }});

    registry.add(EncodingEntry{
        {"phase-angle",
         "theta-PSO's map: x = ((hi-lo) sin(theta) + hi + lo) / 2, theta in [-pi/2, pi/2]",
         {}},
        [](const ParameterSet&, const EncodingContext& c) { return AnyEncoding(PhaseAngle(c)); }});

    registry.add(EncodingEntry{
        {"spherical-chain",
         "SPSO's map: a chain of points, each the previous plus a step (r, elevation, azimuth)",
         {integer_parameter("point_dimension", 0, 0, 3,
                            "coordinates per point, 2 or 3; 0: the problem's (3 for paths)"),
          choice_parameter("convention", "auto", {"auto", "standard", "reference"},
                           "azimuth axis: standard (from +x), reference (the paper's public "
                           "code: from +y), auto (the problem's choice, else standard)"),
          real_parameter("step_factor", 2.0, 1e-9, {},
                         "anchored chains: largest step = step_factor |goal - start| / points"),
          real_parameter("free_step", 0.5, 1e-9, {},
                         "free chains (no start and goal): largest step = free_step x the "
                         "diagonal of the point box; 1 reaches every point pair"),
          real_parameter("elevation_limit", 0.0, 0.0, std::numbers::pi / 2,
                         "largest |elevation| in radians; 0: pi/4 anchored, pi/2 free"),
          real_parameter("azimuth_limit", 0.0, 0.0, 2 * std::numbers::pi,
                         "largest |azimuth - bearing to goal| in radians; 0: pi/4 anchored, "
                         "2 pi free"),
          integer_parameter("chain_length", 0, 0, {},
                            "points per chain: every chain_length-th point starts again from "
                            "the origin; 1: every point one step from the origin (decoupled, "
                            "for functions); 0: one chain through all points (the paper's)"),
          choice_parameter("azimuth", "interval", {"interval", "periodic"},
                           "interval: a bounded range, clamped (the paper's); periodic: one turn, "
                           "wrapped round by optimizers that honour periodic coordinates "
                           "(spso-plus)"),
          choice_parameter("length", "absolute", {"absolute", "to-box-edge"},
                           "the step length r: absolute (r in [0, r_max], a point beyond the box "
                           "clamped onto it) or to-box-edge (r in [0, 1], the fraction of the way "
                           "to the box's edge in the step's direction: nothing clamped)")}},
        [](const ParameterSet& p, const EncodingContext& c) {
            return AnyEncoding(SphericalChain(c, chain_options(p, c)));
        }});

    registry.add(EncodingEntry{
        {"hyperspherical",
         "one D-dimensional spherical vector (r, theta_1..theta_{D-1}) about a centre",
         {real_list_parameter("centre", std::vector<double>{},
                              "the centre; empty: the centre of the problem's box"),
          real_parameter("radius", 0.0, 0.0, {},
                         "largest r; 0: half the diagonal of the problem's box (of the block's "
                         "part of it)"),
          integer_parameter("block_size", 0, 0, {},
                            "coordinates per spherical vector; the vector is cut into blocks "
                            "(2: polar pairs, no poles); 0: one vector of the problem's dimension"),
          choice_parameter("azimuth", "interval", {"interval", "periodic"},
                           "the last angle of each vector: interval (two turns, clamped) or "
                           "periodic (one turn, wrapped round by optimizers that honour periodic "
                           "coordinates)"),
          choice_parameter("length", "absolute", {"absolute", "to-box-edge"},
                           "r: absolute (r in [0, radius], a point beyond the box clamped onto "
                           "it) or to-box-edge (r in [0, 1], the fraction of the way from the "
                           "centre to the box's edge in the vector's direction)")}},
        [](const ParameterSet& p, const EncodingContext& c) {
            Hyperspherical::Options o;
            const auto& centre = p.real_list("centre");
            if (!centre.empty())
                o.centre = Eigen::Map<const Vector>(centre.data(), Eigen::Index(centre.size()));
            if (p.real("radius") > 0) o.radius = p.real("radius");
            o.block_size = std::size_t(p.integer("block_size"));
            o.periodic_azimuth = p.text("azimuth") == "periodic";
            o.length_to_box_edge = p.text("length") == "to-box-edge";
            return AnyEncoding(Hyperspherical(c, o));
        }});
}

}  // namespace starling::encodings
