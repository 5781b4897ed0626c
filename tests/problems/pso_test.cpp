// PSO and SPSO on the sphere, D = 10: they reach the optimum within a stated budget, and a
// run is a function of its seed.
//
// Budgets and tolerances were chosen from measurements (docs/problems.md, "PSO and SPSO on the
// sphere"), with margins, so the assertions hold for any seeds, not just these:
//   PSO, the paper's settings with 100 particles, 20,000 evaluations: the worst of 100 seeds
//     ends at error 7e-5 (shifted or not); we ask for 1e-3.
//   PSO and SPSO with the constriction settings (w = 0.7298, c1 = c2 = 1.49618, no damping;
//     Clerc & Kennedy 2002), 50 particles, 20,000 evaluations: PSO ends below 1e-15 for 100
//     seeds out of 100. SPSO on the shifted sphere (shift_seed 1) ends below 1e-3 in 185 runs of
//     200 (the free chain's azimuth box is [-2 pi, 2 pi], so no direction lies on its edge:
//     encodings/spherical_chain.hpp); the other 15 stop at one of two other points, errors
//     357.1 and 523.4. So we ask that the best of 20 runs ends below 1e-3 and that at least 12
//     of the 20 do (the chance of fewer is 6e-6 at that rate).

#include "starling/algorithms/pso.hpp"
#include "starling/core/encodings/register.hpp"
#include "starling/core/registry.hpp"
#include "starling/core/solve.hpp"
#include "starling/problems/benchmark.hpp"
#include "starling/problems/register.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

using namespace starling;

namespace {

constexpr std::uint64_t budget = 20000;

struct Fixture {
    Registry registry;
    Fixture() {
        encodings::register_components(registry);
        problems::register_components(registry);
    }
    AnyProblem sphere(bool shifted) const {
        const ProblemEntry& entry = registry.problem("sphere");
        std::map<std::string, ParameterValue> given = {{"dimension", std::int64_t(10)}};
        if (shifted) {
            given["shift"] = std::string("random");
            given["shift_seed"] = std::int64_t(1);
        }
        return entry.make(resolve_parameters(entry.info, given, {"test", ""}), {});
    }
};

algorithms::Pso::Settings paper_settings() {
    algorithms::Pso::Settings s;  // w = 1, damping 0.98, c1 = c2 = 1.5, velocity fraction 0.5
    s.population = 100;
    return s;
}

algorithms::Pso::Settings constriction_settings() {
    algorithms::Pso::Settings s;
    s.population = 50;
    s.inertia = 0.7298;
    s.inertia_damping = 1.0;
    s.c1 = s.c2 = 1.49618;
    return s;
}

Termination evaluations(std::uint64_t n) {
    Termination t;
    t.evaluations = n;
    return t;
}

double error_of(const AnyProblem& problem, const RunResult& result) {
    return result.best_fitness - problem.known_optimum()->value;
}

}  // namespace

TEST_CASE("PSO with the paper's settings reaches the sphere's optimum in 20,000 evaluations") {
    const Fixture fixture;
    const AnyOptimizer pso = algorithms::Pso(paper_settings());
    for (bool shifted : {false, true}) {
        const AnyProblem sphere = fixture.sphere(shifted);
        const AnyEncoding cartesian = make_encoding(fixture.registry, "cartesian", sphere);
        for (std::uint64_t seed = 1; seed <= 5; ++seed) {
            const RunResult r = solve(sphere, cartesian, pso, evaluations(budget), seed);
            INFO("shifted " << shifted << " seed " << seed);
            CHECK(r.evaluations == budget);
            CHECK(error_of(sphere, r) < 1e-3);
        }
    }
}

TEST_CASE("PSO with the constriction settings reaches the sphere's optimum") {
    const Fixture fixture;
    const AnyOptimizer pso = algorithms::Pso(constriction_settings());
    const AnyProblem sphere = fixture.sphere(true);
    const AnyEncoding cartesian = make_encoding(fixture.registry, "cartesian", sphere);
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        const RunResult r = solve(sphere, cartesian, pso, evaluations(budget), seed);
        INFO("seed " << seed);
        CHECK(error_of(sphere, r) < 1e-10);
        // The decoded best is the shifted optimum, not the box centre.
        CHECK((r.best_decision - *sphere.known_optimum()->location).norm() < 1e-4);
    }
}

TEST_CASE("SPSO (spherical-chain) reaches the shifted sphere's optimum in the best of 20 runs") {
    const Fixture fixture;
    const AnyOptimizer pso = algorithms::Pso(constriction_settings());
    const AnyProblem sphere = fixture.sphere(true);
    const AnyEncoding chain = make_encoding(fixture.registry, "spherical-chain", sphere);
    REQUIRE(chain.genotype_dimension() == 10);  // 5 points of (r, azimuth)

    // The shifted optimum is reachable by the chain: no step longer than the chain's limit.
    const Bounds& g = chain.genotype_bounds();
    Vector genotype(10);
    chain.encode(as_span(*sphere.known_optimum()->location), as_span(genotype));
    Vector decoded(10);
    chain.decode(as_span(genotype), as_span(decoded));
    REQUIRE((decoded - *sphere.known_optimum()->location).norm() < 1e-9);
    CHECK(g.contains(as_span(genotype)));

    double best = std::numeric_limits<double>::infinity();
    std::size_t successes = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const RunResult r = solve(sphere, chain, pso, evaluations(budget), seed);
        CHECK(r.evaluations == budget);
        const double error = error_of(sphere, r);
        best = std::min(best, error);
        if (error < 1e-3) ++successes;
    }
    INFO("runs below 1e-3: " << successes << " of 20");
    CHECK(best < 1e-3);
    CHECK(successes >= 12);
}

TEST_CASE("the same seed gives identical runs, a different seed different ones") {
    const Fixture fixture;
    const AnyOptimizer pso = algorithms::Pso(constriction_settings());
    const AnyProblem sphere = fixture.sphere(true);
    for (const char* encoding : {"cartesian", "spherical-chain"}) {
        INFO(encoding);
        const AnyEncoding e = make_encoding(fixture.registry, encoding, sphere);
        const RunResult a = solve(sphere, e, pso, evaluations(5000), 17);
        const RunResult b = solve(sphere, e, pso, evaluations(5000), 17);
        const RunResult c = solve(sphere, e, pso, evaluations(5000), 18);
        CHECK(a.best_fitness == b.best_fitness);
        CHECK(a.best_genotype == b.best_genotype);
        REQUIRE(a.trace.size() == b.trace.size());
        for (std::size_t i = 0; i < a.trace.size(); ++i)
            CHECK(a.trace[i].best_fitness == b.trace[i].best_fitness);
        CHECK(a.best_fitness != c.best_fitness);
        CHECK(a.best_genotype != c.best_genotype);
    }
}

TEST_CASE("the problem instance does not depend on the run seed") {
    // A shifted, rotated problem is drawn from its own seeds: two builds are identical.
    const Fixture fixture;
    const ProblemEntry& entry = fixture.registry.problem("rastrigin");
    const ParameterSet p = resolve_parameters(
        entry.info, {{"shift", std::string("random")}, {"rotation", std::string("random")}}, {});
    const AnyProblem a = entry.make(p, {});
    const AnyProblem b = entry.make(p, {});
    CHECK(*a.known_optimum()->location == *b.known_optimum()->location);
    const Vector x = Vector::LinSpaced(10, -5.0, 5.0);
    CHECK(a.evaluate(as_span(x)) == b.evaluate(as_span(x)));
}
