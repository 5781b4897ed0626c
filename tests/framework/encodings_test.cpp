#include "starling/core/encodings/cartesian.hpp"
#include "starling/core/encodings/hyperspherical.hpp"
#include "starling/core/encodings/phase_angle.hpp"
#include "starling/core/encodings/register.hpp"
#include "starling/core/encodings/spherical_chain.hpp"
#include "starling/core/error.hpp"
#include "starling/core/random.hpp"
#include "starling/core/registry.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <vector>

using namespace starling;
using namespace starling::encodings;

namespace {
constexpr double pi = std::numbers::pi;

Vector vec(std::initializer_list<double> v) {
    Vector out(static_cast<Eigen::Index>(v.size()));
    Eigen::Index i = 0;
    for (double x : v)
        out[i++] = x;
    return out;
}

std::vector<double> decode(const auto& encoding, std::vector<double> g) {
    std::vector<double> x(encoding.decision_dimension());
    encoding.decode(g, x);
    return x;
}
}  // namespace

TEST_CASE("cartesian is the identity on the problem's box", "[encodings]") {
    Cartesian c(EncodingContext{Bounds(vec({-1, 0}), vec({1, 10})), std::nullopt});
    CHECK(c.genotype_bounds().lower == vec({-1, 0}));
    CHECK(c.genotype_bounds().upper == vec({1, 10}));
    CHECK(decode(c, {0.5, 7}) == std::vector<double>{0.5, 7});
}

TEST_CASE("phase-angle maps [-pi/2, pi/2] onto the box (paper eq. 17)", "[encodings]") {
    PhaseAngle p(EncodingContext{Bounds(vec({2, -4}), vec({6, 4})), std::nullopt});
    CHECK(p.genotype_bounds().lower == vec({-pi / 2, -pi / 2}));
    CHECK(p.genotype_bounds().upper == vec({pi / 2, pi / 2}));
    // theta = 0 -> the middle; +-pi/2 -> the ends; pi/6 -> lo + (hi-lo)(1 + 1/2)/2.
    auto x = decode(p, {0.0, pi / 2});
    CHECK(x[0] == Approx(4.0));
    CHECK(x[1] == Approx(4.0));
    x = decode(p, {-pi / 2, pi / 6});
    CHECK(x[0] == Approx(2.0));
    CHECK(x[1] == Approx(-4 + 8 * 0.75));
    std::vector<double> g(2);
    p.encode(std::vector<double>{5.0, -1.0}, g);
    CHECK(decode(p, g)[0] == Approx(5.0));
    CHECK(decode(p, g)[1] == Approx(-1.0));
}

TEST_CASE("spherical-chain builds the paper's box from the anchor", "[encodings][spherical]") {
    // Start (0,0,0), goal (30,40,0): |goal-start| = 50; N = 2 points -> r_max = 2*50/2 = 50.
    const Bounds box(vec({-100, -100, 0, -100, -100, 0}), vec({100, 100, 50, 100, 100, 50}));
    ChainAnchor anchor{vec({0, 0, 0}), vec({30, 40, 0}), 3, ""};
    SphericalChain chain(EncodingContext{box, anchor}, {});
    const double phi0 = std::atan2(40.0, 30.0);
    CHECK(chain.points() == 2);
    CHECK(chain.azimuth_centre() == Approx(phi0));
    const Bounds& g = chain.genotype_bounds();
    CHECK(g.lower == vec({0, -pi / 4, phi0 - pi / 4, 0, -pi / 4, phi0 - pi / 4}));
    CHECK(g.upper[0] == Approx(50.0));
    CHECK(g.upper[1] == Approx(pi / 4));
    CHECK(g.upper[2] == Approx(phi0 + pi / 4));
}

TEST_CASE("spherical-chain decodes steps from the previous point", "[encodings][spherical]") {
    const Bounds box(vec({-100, -100, 0, -100, -100, 0}), vec({100, 100, 50, 100, 100, 50}));
    ChainAnchor anchor{vec({0, 0, 10}), vec({30, 40, 10}), 3, ""};
    const double phi0 = std::atan2(40.0, 30.0);

    SECTION("standard convention: azimuth from +x, the bearing points at the goal") {
        SphericalChain chain(EncodingContext{box, anchor}, {});
        // Step 1: r = 25 towards the goal, flat -> (15, 20, 10).
        // Step 2: r = 10, elevation 30 degrees, azimuth 90 degrees (+y), as hand-computed:
        //   dx = 10 cos30 cos90 = 0, dy = 10 cos30 sin90 = 8.660254, dz = 10 sin30 = 5.
        const auto x = decode(chain, {25, 0, phi0, 10, pi / 6, pi / 2});
        CHECK(x[0] == Approx(15));
        CHECK(x[1] == Approx(20));
        CHECK(x[2] == Approx(10));
        CHECK(x[3] == Approx(15).margin(1e-12));
        CHECK(x[4] == Approx(20 + 8.660254037844386));
        CHECK(x[5] == Approx(15));
    }
    SECTION("reference convention: azimuth from +y (the public code)") {
        SphericalChain::Options o;
        o.convention = SphericalChain::Convention::reference;
        SphericalChain chain(EncodingContext{box, anchor}, o);
        // x takes sin(phi), y takes cos(phi): r = 25 at phi0 -> (25*0.8, 25*0.6) = (20, 15).
        const auto x = decode(chain, {25, 0, phi0, 0, 0, phi0});
        CHECK(x[0] == Approx(20));
        CHECK(x[1] == Approx(15));
        CHECK(x[3] == Approx(20));  // r = 0 repeats the point
        CHECK(x[4] == Approx(15));
    }
    SECTION("the problem can ask for its convention through the anchor") {
        // register.cpp maps convention=auto to the anchor's; here we check the option itself.
        SphericalChain::Options o;
        o.convention = SphericalChain::Convention::reference;
        SphericalChain chain(EncodingContext{box, anchor}, o);
        CHECK(chain.repair_rule().find("clamp-chain") != std::string::npos);
    }
}

TEST_CASE("spherical-chain clamps each point and builds the next from the clamped one",
          "[encodings][spherical]") {
    // x is limited to [0, 12]: the first step wants x = 20, is clamped to 12, and the second
    // step (+5 along x) starts from 12, not from 20.
    const Bounds box(vec({0, 0, 0, 0, 0, 0}), vec({12, 100, 100, 12, 100, 100}));
    ChainAnchor anchor{vec({0, 0, 50}), vec({20, 0, 50}), 3, ""};
    SphericalChain chain(EncodingContext{box, anchor}, {});
    const auto x = decode(chain, {20, 0, 0, 5, 0, pi / 2});
    CHECK(x[0] == 12.0);
    CHECK(x[3] == Approx(12.0));
    CHECK(x[4] == Approx(5.0));
    for (std::size_t i = 0; i < x.size(); ++i) {
        CHECK(x[i] >= box.lower[Eigen::Index(i)]);
        CHECK(x[i] <= box.upper[Eigen::Index(i)]);
    }
}

TEST_CASE("spherical-chain on a benchmark box: free chains of 2-D or 3-D points",
          "[encodings][spherical]") {
    const Bounds box = Bounds::uniform(6, -5, 5);
    SphericalChain two(EncodingContext{box, std::nullopt}, {.point_dimension = 2});
    CHECK(two.points() == 3);
    CHECK(two.origin() == vec({0, 0}));
    CHECK(two.genotype_bounds().upper[0] == Approx(0.5 * std::sqrt(200.0)));
    CHECK(two.genotype_bounds().lower[1] == Approx(-2 * pi));
    // (r, phi) = (2, 0), (1, pi/2), (3, pi): (2,0) -> (2,1) -> (-1,1).
    const auto x = decode(two, {2, 0, 1, pi / 2, 3, pi});
    CHECK(x[0] == Approx(2));
    CHECK(x[1] == Approx(0).margin(1e-12));
    CHECK(x[2] == Approx(2));
    CHECK(x[3] == Approx(1));
    CHECK(x[4] == Approx(-1));
    CHECK(x[5] == Approx(1));
    SphericalChain three(EncodingContext{box, std::nullopt}, {});
    CHECK(three.points() == 2);
    CHECK(three.point_dimension() == 3);
    CHECK_THROWS_WITH(SphericalChain(EncodingContext{Bounds::uniform(7, -1, 1), std::nullopt},
                                     {.point_dimension = 3}),
                      Catch::Contains("not a multiple"));
}

TEST_CASE("spherical-chain free_step: a free chain with the full diagonal reaches far pairs",
          "[encodings][spherical]") {
    // Two 3-d points at opposite corners of [-5, 5]^3: the second step is the full diagonal.
    const Bounds box = Bounds::uniform(6, -5, 5);
    const std::vector<double> far{-5, -5, -5, 5, 5, 5};
    const double diagonal = std::sqrt(300.0);
    for (const double free_step : {0.5, 1.0}) {
        INFO("free_step " << free_step);
        SphericalChain chain(EncodingContext{box, std::nullopt}, {.free_step = free_step});
        CHECK(chain.genotype_bounds().upper[0] == Approx(free_step * diagonal));
        std::vector<double> g(6);
        chain.encode(far, g);
        const auto x = decode(chain, g);
        double error = 0.0;
        for (std::size_t i = 0; i < x.size(); ++i)
            error = std::max(error, std::abs(x[i] - far[i]));
        if (free_step == 1.0)
            CHECK(error < 1e-9);
        else
            CHECK(error > 1.0);  // the second step is cut to half the diagonal
    }
}

TEST_CASE("spherical-chain encode inverts decode inside the box", "[encodings][spherical]") {
    const Bounds box(vec({-100, -100, 0, -100, -100, 0, -100, -100, 0}),
                     vec({100, 100, 50, 100, 100, 50, 100, 100, 50}));
    ChainAnchor anchor{vec({0, 0, 10}), vec({60, 60, 10}), 3, ""};
    for (auto convention :
         {SphericalChain::Convention::standard, SphericalChain::Convention::reference}) {
        SphericalChain chain(EncodingContext{box, anchor}, {.convention = convention});
        const std::vector<double> g{10, 0.1,  chain.azimuth_centre() + 0.2,
                                    20, -0.3, chain.azimuth_centre() - 0.5,
                                    5,  0.5,  chain.azimuth_centre()};
        const auto x = decode(chain, g);
        std::vector<double> back(g.size());
        chain.encode(x, back);
        for (std::size_t i = 0; i < g.size(); ++i)
            CHECK(back[i] == Approx(g[i]).margin(1e-12));
    }
}

TEST_CASE("hyperspherical decodes about the centre and round-trips", "[encodings]") {
    const Bounds box = Bounds::uniform(3, -10, 10);
    Hyperspherical h(EncodingContext{box, std::nullopt}, {});
    CHECK(h.genotype_bounds().upper[0] == Approx(0.5 * std::sqrt(3 * 400.0)));
    CHECK(h.genotype_bounds().upper[1] == Approx(pi));
    CHECK(h.genotype_bounds().lower[2] == Approx(-2 * pi));
    // r = 2, theta1 = pi/2, theta2 = pi/2: x = (2 cos90, 2 sin90 cos90, 2 sin90 sin90) = (0,0,2).
    auto x = decode(h, {2, pi / 2, pi / 2});
    CHECK(x[0] == Approx(0).margin(1e-12));
    CHECK(x[1] == Approx(0).margin(1e-12));
    CHECK(x[2] == Approx(2));
    // Beyond the box: clamped.
    x = decode(h, {17, 0, 0});
    CHECK(x[0] == 10.0);
    const std::vector<double> point{3, -4, 5};
    std::vector<double> g(3);
    h.encode(point, g);
    x = decode(h, g);
    for (int i = 0; i < 3; ++i)
        CHECK(x[std::size_t(i)] == Approx(point[std::size_t(i)]));
    Hyperspherical shifted(EncodingContext{box, std::nullopt},
                           {.centre = vec({1, 1, 1}), .radius = 2.0});
    x = decode(shifted, {1, 0, 0});
    CHECK(x[0] == Approx(2));
    CHECK(x[1] == Approx(1));
}

TEST_CASE("an encoding written for 0.1.0, with repair() for repair_rule(), still works",
          "[encodings]") {
    // The rename is kept compatible for one release (encoding.hpp, docs/writing-a-plugin.md).
    struct Written010 {
        Bounds box = Bounds::uniform(2, 0.0, 1.0);
        std::string name() const { return "written-for-0.1.0"; }
        const Bounds& genotype_bounds() const { return box; }
        std::size_t decision_dimension() const { return 2; }
        std::string repair() const { return "clamp: the old name"; }
        void decode(std::span<const double> g, std::span<double> x) const {
            std::copy(g.begin(), g.end(), x.begin());
        }
    };
    static_assert(Encoding<Written010>);
    const AnyEncoding old = Written010{};
    CHECK(old.repair_rule() == "clamp: the old name");
    const AnyEncoding cartesian = Cartesian(EncodingContext{Bounds::uniform(2, 0.0, 1.0), {}});
    CHECK_FALSE(cartesian.repair_rule().empty());
}

namespace {

// The coordinates where two decision vectors differ by more than rounding.
std::vector<std::size_t> moved(const std::vector<double>& a, const std::vector<double>& b) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::abs(a[i] - b[i]) > 1e-9) out.push_back(i);
    return out;
}

ParameterSet encoding_parameters(const Registry& registry, const std::string& name,
                                 const std::map<std::string, ParameterValue>& given) {
    return resolve_parameters(registry.encoding(name).info, given, ConfigLocation{"test", name});
}

}  // namespace

TEST_CASE("spherical-chain chain_length 1: a step moves its own point and no other",
          "[encodings][spherical]") {
    const Bounds box = Bounds::uniform(9, -10, 10);  // three 3-d points
    const std::vector<double> g{3, 0.1, 0.5, 4, -0.2, 1.0, 2, 0.3, -2.0};
    std::vector<double> changed = g;
    changed[0] = 5;     // the first point's step length
    changed[2] = -1.5;  // and its azimuth
    SphericalChain whole(EncodingContext{box, std::nullopt}, {});
    SphericalChain decoupled(EncodingContext{box, std::nullopt}, {.chain_length = 1});
    CHECK(whole.chain_length() == 3);  // 0: one chain through the three points
    CHECK(decoupled.chain_length() == 1);
    // One chain: the first step carries every point after it.
    CHECK(moved(decode(whole, g), decode(whole, changed)) ==
          std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7, 8});
    // Decoupled: only the first point's three coordinates move.
    CHECK(moved(decode(decoupled, g), decode(decoupled, changed)) ==
          std::vector<std::size_t>{0, 1, 2});
    // Each point is the origin plus its own step: (4, -0.2, 1.0) from the centre (0, 0, 0).
    const auto x = decode(decoupled, g);
    CHECK(x[3] == Approx(4 * std::cos(-0.2) * std::cos(1.0)));
    CHECK(x[4] == Approx(4 * std::cos(-0.2) * std::sin(1.0)));
    CHECK(x[5] == Approx(4 * std::sin(-0.2)));
    // Round trip.
    std::vector<double> back(g.size());
    decoupled.encode(x, back);
    for (std::size_t i = 0; i < g.size(); ++i)
        CHECK(back[i] == Approx(g[i]).margin(1e-12));
}

TEST_CASE("spherical-chain chain_length 2: chains of two points, each from the origin",
          "[encodings][spherical]") {
    const Bounds box = Bounds::uniform(8, -10, 10);  // four 2-d points
    SphericalChain pairs(EncodingContext{box, std::nullopt}, {.chain_length = 2});
    // (r, phi): (1, 0), (1, pi/2), (2, pi), (1, -pi/2)
    const auto x = decode(pairs, {1, 0, 1, pi / 2, 2, pi, 1, -pi / 2});
    CHECK(x[0] == Approx(1));
    CHECK(x[1] == Approx(0).margin(1e-12));
    CHECK(x[2] == Approx(1));  // chained to the first point
    CHECK(x[3] == Approx(1));
    CHECK(x[4] == Approx(-2));  // a new chain from the origin
    CHECK(x[5] == Approx(0).margin(1e-12));
    CHECK(x[6] == Approx(-2));
    CHECK(x[7] == Approx(-1));
    // Anchored chains (paths) keep one chain by default.
    ChainAnchor anchor{vec({0, 0, 0}), vec({30, 40, 0}), 3, ""};
    const Bounds path_box = Bounds::uniform(6, -100, 100);
    CHECK(SphericalChain(EncodingContext{path_box, anchor}, {}).chain_length() == 2);
}

TEST_CASE("spherical-chain azimuth periodic: one turn, declared periodic, a and a + 2 pi alike",
          "[encodings][spherical]") {
    const Bounds box = Bounds::uniform(6, -10, 10);
    SphericalChain chain(EncodingContext{box, std::nullopt},
                         {.chain_length = 1, .periodic_azimuth = true});
    CHECK(chain.genotype_bounds().lower[2] == Approx(-pi));
    CHECK(chain.genotype_bounds().upper[2] == Approx(pi));
    CHECK(chain.genotype_bounds().upper[5] - chain.genotype_bounds().lower[5] == Approx(2 * pi));
    CHECK(chain.periodic_coordinates() == std::vector<std::size_t>{2, 5});
    const AnyEncoding any = chain;
    CHECK(std::vector<std::size_t>(any.periodic_coordinates().begin(),
                                   any.periodic_coordinates().end()) ==
          std::vector<std::size_t>{2, 5});
    // The default declares nothing periodic, nor does an encoding without the member.
    CHECK(SphericalChain(EncodingContext{box, std::nullopt}, {}).periodic_coordinates().empty());
    CHECK(
        AnyEncoding(Cartesian(EncodingContext{box, std::nullopt})).periodic_coordinates().empty());
    for (const double a : {-3.0, -0.5, 0.0, 1.2, 3.1}) {
        INFO("azimuth " << a);
        const auto x = decode(chain, {4, 0.3, a, 2, -0.4, -a});
        const auto turned = decode(chain, {4, 0.3, a + 2 * pi, 2, -0.4, -a - 2 * pi});
        for (std::size_t i = 0; i < x.size(); ++i)
            CHECK(turned[i] == Approx(x[i]).margin(1e-12));
    }
    // Encode lands inside the one turn.
    std::vector<double> g(6);
    chain.encode(std::vector<double>{-3, -0.1, 1, -2, 0.1, -1}, g);
    CHECK(chain.genotype_bounds().contains(g));
    CHECK_THROWS_WITH(SphericalChain(EncodingContext{box, std::nullopt},
                                     {.azimuth_limit = 1.0, .periodic_azimuth = true}),
                      Catch::Contains("azimuth_limit"));
}

TEST_CASE("spherical-chain and hyperspherical new options decode inside the box",
          "[encodings][spherical]") {
    const Bounds box(vec({-5, 0, -1, -5, 0, -1}), vec({5, 2, 1, 5, 2, 1}));
    SphericalChain chain(EncodingContext{box, std::nullopt},
                         {.chain_length = 1, .periodic_azimuth = true});
    Hyperspherical blocks(EncodingContext{box, std::nullopt},
                          {.block_size = 2, .periodic_azimuth = true});
    SphericalChain chain_to_edge(
        EncodingContext{box, std::nullopt},
        {.chain_length = 1, .periodic_azimuth = true, .length_to_box_edge = true});
    Hyperspherical blocks_to_edge(EncodingContext{box, std::nullopt},
                                  {.block_size = 4, .length_to_box_edge = true});
    Random random(7);
    for (int k = 0; k < 200; ++k) {
        for (const AnyEncoding& e : {AnyEncoding(chain), AnyEncoding(blocks),
                                     AnyEncoding(chain_to_edge), AnyEncoding(blocks_to_edge)}) {
            const Bounds& gb = e.genotype_bounds();
            std::vector<double> g(gb.size()), x(e.decision_dimension());
            for (std::size_t i = 0; i < g.size(); ++i)
                g[i] = gb.lower[Eigen::Index(i)] + gb.width(i) * random.uniform();
            e.decode(g, x);
            CHECK(box.contains(x));
        }
    }
}

TEST_CASE("hyperspherical block_size: blocks of the vector, each its own spherical vector",
          "[encodings]") {
    const Bounds box = Bounds::uniform(5, -10, 10);
    Hyperspherical whole(EncodingContext{box, std::nullopt}, {});
    Hyperspherical pairs(EncodingContext{box, std::nullopt}, {.block_size = 2});
    CHECK(whole.block_size() == 5);
    CHECK(pairs.block_size() == 2);
    // Blocks (x1, x2), (x3, x4), (x5): (r, phi), (r, phi), (r) with r in [-r_max, r_max].
    const Bounds& gb = pairs.genotype_bounds();
    CHECK(gb.upper[0] == Approx(0.5 * std::sqrt(800.0)));
    CHECK(gb.lower[0] == 0.0);
    CHECK(gb.lower[1] == Approx(-2 * pi));  // the interval azimuth: two turns
    CHECK(gb.upper[2] == Approx(0.5 * std::sqrt(800.0)));
    CHECK(gb.lower[4] == Approx(-10));
    CHECK(gb.upper[4] == Approx(10));
    CHECK(pairs.periodic_coordinates().empty());
    const std::vector<double> g{3, 0.5, 4, -2.0, -7};
    const auto x = decode(pairs, g);
    CHECK(x[0] == Approx(3 * std::cos(0.5)));
    CHECK(x[1] == Approx(3 * std::sin(0.5)));
    CHECK(x[2] == Approx(4 * std::cos(-2.0)));
    CHECK(x[3] == Approx(4 * std::sin(-2.0)));
    CHECK(x[4] == Approx(-7));
    // An angle moves its own block only; in one vector theta_1 moves all but the first.
    std::vector<double> changed = g;
    changed[1] = 1.5;
    CHECK(moved(x, decode(pairs, changed)) == std::vector<std::size_t>{0, 1});
    const std::vector<double> one{6, 1.0, 1.2, 0.7, 0.4};
    std::vector<double> one_changed = one;
    one_changed[1] = 1.3;
    CHECK(moved(decode(whole, one), decode(whole, one_changed)) ==
          std::vector<std::size_t>{0, 1, 2, 3, 4});
    // Round trip; and a periodic azimuth: one turn, a and a + 2 pi alike.
    const std::vector<double> point{3, -4, 5, 1, -2};
    std::vector<double> back(5);
    pairs.encode(point, back);
    const auto again = decode(pairs, back);
    for (std::size_t i = 0; i < 5; ++i)
        CHECK(again[i] == Approx(point[i]));
    Hyperspherical periodic(EncodingContext{box, std::nullopt},
                            {.block_size = 3, .periodic_azimuth = true});
    CHECK(periodic.periodic_coordinates() == std::vector<std::size_t>{2, 4});
    CHECK(periodic.genotype_bounds().upper[2] == Approx(pi));
    CHECK(periodic.genotype_bounds().lower[4] == Approx(-pi));
    const auto a = decode(periodic, {5, 1.0, 2.5, 4, -3.0});
    const auto b = decode(periodic, {5, 1.0, 2.5 - 2 * pi, 4, -3.0 + 2 * pi});
    for (std::size_t i = 0; i < 5; ++i)
        CHECK(b[i] == Approx(a[i]).margin(1e-12));
}

TEST_CASE("hyperspherical block_size 0 and block_size D decode the same bits", "[encodings]") {
    const Bounds box = Bounds::uniform(7, -3, 4);
    Hyperspherical whole(EncodingContext{box, std::nullopt}, {});
    Hyperspherical same(EncodingContext{box, std::nullopt}, {.block_size = 7});
    CHECK(whole.genotype_bounds().lower == same.genotype_bounds().lower);
    CHECK(whole.genotype_bounds().upper == same.genotype_bounds().upper);
    const std::vector<double> g{2.5, 0.3, 2.9, 1.1, 0.2, 1.7, -4.0};
    CHECK(decode(whole, g) == decode(same, g));
}

TEST_CASE("the encodings' new options are refused with their names when wrong", "[encodings]") {
    Registry registry;
    register_components(registry);
    auto bad = [&](const std::string& name, const std::string& key, ParameterValue value) {
        return encoding_parameters(registry, name, {{key, std::move(value)}});
    };
    CHECK_THROWS_WITH(bad("spherical-chain", "chain_length", std::int64_t(-1)),
                      Catch::Contains("chain_length"));
    CHECK_THROWS_WITH(bad("spherical-chain", "azimuth", std::string("wrapped")),
                      Catch::Contains("azimuth") && Catch::Contains("periodic"));
    CHECK_THROWS_WITH(bad("hyperspherical", "block_size", std::int64_t(-2)),
                      Catch::Contains("block_size"));
    CHECK_THROWS_WITH(bad("hyperspherical", "azimuth", std::string("clamped")),
                      Catch::Contains("azimuth"));
    CHECK_THROWS_WITH(bad("spherical-chain", "length", std::string("far")),
                      Catch::Contains("length") && Catch::Contains("to-box-edge"));
    CHECK_THROWS_WITH(bad("hyperspherical", "length", std::string("far")),
                      Catch::Contains("length"));
    // A periodic azimuth spans one turn: a limit other than pi contradicts it.
    const ParameterSet both =
        encoding_parameters(registry, "spherical-chain",
                            {{"azimuth", std::string("periodic")}, {"azimuth_limit", 0.5}});
    const EncodingContext context{Bounds::uniform(6, -1, 1), std::nullopt};
    CHECK_THROWS_AS(registry.encoding("spherical-chain").make(both, context), ConfigError);
    CHECK_THROWS_WITH(registry.encoding("spherical-chain").make(both, context),
                      Catch::Contains("azimuth_limit"));
    const ParameterSet fine = encoding_parameters(
        registry, "spherical-chain",
        {{"azimuth", std::string("periodic")}, {"chain_length", std::int64_t(1)}});
    CHECK(registry.encoding("spherical-chain").make(fine, context).periodic_coordinates().size() ==
          2);
}

TEST_CASE("length to-box-edge: r is the fraction of the way to the box's edge, nothing clamped",
          "[encodings][spherical]") {
    // A 2-d point box [-4, 6] x [-1, 1] about its centre (1, 0).
    const Bounds box(vec({-4, -1}), vec({6, 1}));
    SphericalChain chain(EncodingContext{box, std::nullopt},
                         {.chain_length = 1, .length_to_box_edge = true});
    CHECK(chain.genotype_bounds().lower[0] == 0.0);
    CHECK(chain.genotype_bounds().upper[0] == 1.0);
    // Along +x the edge is 5 away, along +y 1 away, along 45 degrees the top edge at sqrt(2).
    auto x = decode(chain, {1.0, 0.0});
    CHECK(x[0] == Approx(6));
    CHECK(x[1] == Approx(0).margin(1e-12));
    x = decode(chain, {0.5, pi / 2});
    CHECK(x[0] == Approx(1));
    CHECK(x[1] == Approx(0.5));
    x = decode(chain, {1.0, pi / 4});
    CHECK(x[0] == Approx(2));
    CHECK(x[1] == Approx(1));
    // Absolute steps of the same genotypes beyond the edge are all clamped onto one point; to
    // the edge, distinct r stay distinct.
    SphericalChain absolute(EncodingContext{box, std::nullopt}, {.chain_length = 1});
    CHECK(decode(absolute, {3.0, pi / 2}) == decode(absolute, {4.0, pi / 2}));
    CHECK(decode(chain, {0.6, pi / 2}) != decode(chain, {0.8, pi / 2}));
    // Round trips, for the chain and the hyperspherical blocks.
    Hyperspherical blocks(EncodingContext{Bounds::uniform(5, -10, 10), std::nullopt},
                          {.block_size = 2, .length_to_box_edge = true});
    CHECK(blocks.genotype_bounds().upper[0] == 1.0);
    CHECK(blocks.genotype_bounds().lower[4] == -1.0);  // the block of one coordinate
    const auto edge = decode(blocks, {1.0, pi / 4, 0.5, 0.0, -1.0});
    CHECK(edge[0] == Approx(10));
    CHECK(edge[1] == Approx(10));
    CHECK(edge[2] == Approx(5));
    CHECK(edge[4] == Approx(-10));
    const std::vector<double> point{3, -4, 5, 1, -2};
    std::vector<double> g(5);
    blocks.encode(point, g);
    CHECK(blocks.genotype_bounds().contains(g));
    const auto back = decode(blocks, g);
    for (std::size_t i = 0; i < 5; ++i)
        CHECK(back[i] == Approx(point[i]));
    std::vector<double> h(2);
    chain.encode(std::vector<double>{-2.5, 0.3}, h);
    const auto again = decode(chain, h);
    CHECK(again[0] == Approx(-2.5));
    CHECK(again[1] == Approx(0.3));
    CHECK_THROWS_WITH(Hyperspherical(EncodingContext{Bounds::uniform(4, -1, 1), std::nullopt},
                                     {.radius = 2.0, .length_to_box_edge = true}),
                      Catch::Contains("radius"));
}
