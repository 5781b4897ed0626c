// A starling problem, through an encoding, as a pagmo user-defined problem.
#include "starling/pagmo/problem_adapter.hpp"

#include "starling/core/error.hpp"

#include "test_problems.hpp"

#include <catch2/catch.hpp>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

using starling::pagmo_bridge::StarlingUdp;
namespace testing = starling::testing;

namespace {

StarlingUdp unit_box_sphere(std::size_t dimension) {
    starling::AnyProblem problem = testing::Sphere(dimension);
    starling::AnyEncoding encoding =
        testing::UnitBox(starling::EncodingContext{problem.bounds(), std::nullopt});
    return StarlingUdp(problem, encoding);
}

}  // namespace

TEST_CASE("StarlingUdp shows pagmo the genotype box and evaluates the decoded genotype") {
    const StarlingUdp udp = unit_box_sphere(3);
    const auto [lower, upper] = udp.get_bounds();
    CHECK(lower == std::vector<double>{0.0, 0.0, 0.0});
    CHECK(upper == std::vector<double>{1.0, 1.0, 1.0});
    // g = 0.5 decodes to the origin, g = 0 to the corner (-5, -5, -5).
    CHECK(udp.fitness({0.5, 0.5, 0.5})[0] == 0.0);
    CHECK(udp.fitness({0.0, 0.0, 0.0})[0] == Approx(75.0));
    CHECK(udp.fitness({1.0, 0.5, 0.0})[0] == Approx(50.0));
    CHECK(udp.evaluations() == 3);
    CHECK(udp.get_name() == "starling test-sphere via test-unit-box");
}

TEST_CASE("StarlingUdp evaluates a batch like single genotypes and counts each one") {
    const StarlingUdp udp = unit_box_sphere(2);
    const std::vector<double> batch = {0.5, 0.5, 0.0, 1.0, 0.25, 0.75, 0.1, 0.9};
    const auto f = udp.batch_fitness(batch);
    REQUIRE(f.size() == 4);
    for (std::size_t i = 0; i < 4; ++i)
        CHECK(f[i] == udp.fitness({batch[2 * i], batch[2 * i + 1]})[0]);
    CHECK(udp.evaluations() == 8);
    CHECK_THROWS_AS(udp.batch_fitness({0.5, 0.5, 0.5}), starling::Error);
}

TEST_CASE("StarlingUdp projects out-of-box genotypes before decoding") {
    const StarlingUdp udp = unit_box_sphere(3);
    CHECK(udp.fitness({2.0, -1.0, 0.5})[0] == udp.fitness({1.0, 0.0, 0.5})[0]);
    const starling::Vector x = udp.decode({2.0, -1.0, 0.5});
    CHECK(x[0] == 5.0);
    CHECK(x[1] == -5.0);
    CHECK(x[2] == 0.0);
}

TEST_CASE("pagmo's de minimises a starling problem through the adapter, every evaluation counted") {
    const StarlingUdp udp = unit_box_sphere(3);
    pagmo::problem problem{udp};
    pagmo::population population{problem, 20u, 3u};
    population = pagmo::algorithm{pagmo::de(150u)}.evolve(population);
    CHECK(population.champion_f()[0] < 1e-6);
    // Copies of the UDP share one counter; pagmo's own count of the evolved population agrees.
    CHECK(udp.evaluations() == population.get_problem().get_fevals());
    CHECK(udp.evaluations() > 20);
}

TEST_CASE("StarlingUdp refuses a problem and encoding that do not fit together") {
    starling::AnyProblem three = testing::Sphere(3);
    starling::AnyProblem four = testing::Sphere(4);
    CHECK_THROWS_AS(StarlingUdp(three, testing::cartesian_for(four)), starling::Error);
    CHECK_THROWS_AS(StarlingUdp().fitness({0.0}), starling::Error);
}
