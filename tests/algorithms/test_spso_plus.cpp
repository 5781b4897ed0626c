// spso-plus (algorithms/include/starling/algorithms/spso_plus.hpp): each mechanism's switch does
// what it says, observed through the optimizer's report and the run's own counters. The
// registry-driven contract tests (test_run_contract.cpp) cover its Run contract.

#include "algorithm_testing.hpp"

#include "starling/algorithms/pso.hpp"
#include "starling/algorithms/spso_plus.hpp"
#include "starling/core/error.hpp"
#include "starling/core/vector_math.hpp"

#include <Eigen/QR>
#include <catch2/catch.hpp>

#include <numbers>

using namespace starling;
using namespace starling::testing;
using algorithms::SpsoPlus;

namespace {

// Every mechanism off: one swarm, global best, damped inertia, constant c1 and c2, the
// population's size kept, no opposition, restart, local search or polish.
SpsoPlus::Settings plain(std::size_t population) {
    SpsoPlus::Settings s;
    s.population = population;
    s.swarms = 1;
    s.opposition = false;
    s.inertia_schedule = SpsoPlus::Inertia::damped;
    s.time_varying_acceleration = false;
    s.c1 = s.c2 = 1.5;
    s.population_end = 0;
    s.polish = 0.0;
    return s;
}

struct Outcome {
    SpsoPlus::Report report;
    Fitness run_best;
    Vector run_best_genotype;
    std::uint64_t evaluations = 0;
    std::uint64_t initial_evaluations = 0;  // counted at the end of the initial population
    std::uint64_t iterations = 0;
};

struct InitialCount final : Observer {
    std::uint64_t evaluations = 0;
    bool seen = false;
    Verdict on_iteration(const Progress& p) override {
        if (!seen && p.iteration == 0) {
            evaluations = p.evaluations;
            seen = true;
        }
        return Verdict::proceed;
    }
};

Outcome run_spso_plus(const SpsoPlus::Settings& settings, const AnyProblem& problem,
                      const Termination& termination, std::uint64_t seed,
                      const std::string& encoding = "cartesian") {
    const AnyEncoding e = make_encoding(test_registry(), encoding, problem);
    InitialCount initial;
    Run run(problem, e, termination, seed, {&initial}, RunOptions{.check_bounds = true});
    Outcome out;
    out.report = SpsoPlus(settings).optimize_with_report(run);
    out.run_best = run.best();
    out.run_best_genotype = run.best_genotype();
    out.evaluations = run.evaluations();
    out.iterations = run.iteration();
    out.initial_evaluations = initial.evaluations;
    return out;
}

// The spso-plus rows of configs/experiments/beyond-the-paper-spherical.yaml for functions (one
// swarm, w from 0.9 to 0.2, constant c1 = c2 = 1.49618), with the default polish.
SpsoPlus::Settings settings_for_functions() {
    SpsoPlus::Settings s;
    s.population = 50;
    s.swarms = 1;
    s.inertia = 0.9;
    s.inertia_end = 0.2;
    s.time_varying_acceleration = false;
    s.c1 = s.c2 = 1.49618;
    return s;
}

}  // namespace

TEST_CASE("spso-plus is registered next to the faithful spso, with its encoding and rules",
          "[algorithms][spso-plus]") {
    const AlgorithmEntry& plus = test_registry().algorithm("spso-plus");
    const AlgorithmEntry& spso = test_registry().algorithm("spso");
    CHECK(plus.default_encoding == "spherical-chain");
    CHECK(plus.default_encoding == spso.default_encoding);
    CHECK(plus.run_defaults.constraints == spso.run_defaults.constraints);
    CHECK(plus.run_defaults.initialization == spso.run_defaults.initialization);
    CHECK(make_algorithm("spso-plus").name() == "spso-plus");
    // The faithful spso is still the paper's Pso, not the new optimizer.
    CHECK(make_algorithm("spso").extract<algorithms::Pso>() != nullptr);
    CHECK(make_algorithm("spso-plus").extract<SpsoPlus>() != nullptr);
}

TEST_CASE("spso-plus: the same seed gives the same numbers, another seed others",
          "[algorithms][spso-plus]") {
    const AnyProblem problem = ToyPath{};
    SpsoPlus::Settings s;  // the defaults: sub-swarms, the schedules, the shrinking and the polish
    s.population = 30;
    s.restart_after = 5;
    s.restart_tolerance = 1e-3;
    s.local_search_every = 3;
    s.local_search_evaluations = 10;
    const Outcome a = run_spso_plus(s, problem, evaluations(6000), 7, "spherical-chain");
    const Outcome b = run_spso_plus(s, problem, evaluations(6000), 7, "spherical-chain");
    const Outcome c = run_spso_plus(s, problem, evaluations(6000), 8, "spherical-chain");
    CHECK(a.run_best.cost == b.run_best.cost);
    CHECK(a.run_best_genotype == b.run_best_genotype);
    CHECK(a.report.restarts == b.report.restarts);
    CHECK(a.report.local_search_successes == b.report.local_search_successes);
    CHECK(a.run_best_genotype != c.run_best_genotype);
}

TEST_CASE("spso-plus: restarts happen on stagnation and keep the best", "[algorithms][spso-plus]") {
    const AnyProblem problem = ShiftedSphere(5);
    SpsoPlus::Settings s = plain(20);
    s.restart_after = 3;
    // Asking for a 50 % improvement every 3 iterations: the swarm soon stagnates by that measure.
    s.restart_tolerance = 0.5;
    for (const bool keeps : {true, false}) {
        INFO("restart_keeps_best " << keeps);
        s.restart_keeps_best = keeps;
        const Outcome o = run_spso_plus(s, problem, evaluations(8000), 3);
        CHECK(o.report.restarts > 0);
        // A restart's fresh population is evaluated in the run's budget.
        CHECK(o.evaluations == 8000);
        CHECK(o.report.swarm_evaluations == o.evaluations);
        // The best ever evaluated (which the run records) is what the optimizer ends with: no
        // restart lost it.
        CHECK(o.report.global_best == o.run_best);
    }
    SECTION("restart_after 0: never") {
        s.restart_after = 0;
        const Outcome o = run_spso_plus(s, problem, evaluations(8000), 3);
        CHECK(o.report.restarts == 0);
    }
    SECTION("a tolerance the swarm keeps meeting: no restart") {
        s.restart_tolerance = 0.0;
        s.restart_after = 1000;  // longer than the run
        const Outcome o = run_spso_plus(s, problem, evaluations(8000), 3);
        CHECK(o.report.restarts == 0);
    }
}

TEST_CASE("spso-plus: the local search's evaluations count in the budget",
          "[algorithms][spso-plus]") {
    const AnyProblem problem = ShiftedSphere(5);
    SpsoPlus::Settings s = plain(20);
    s.local_search_every = 2;
    s.local_search_evaluations = 15;
    const Outcome on = run_spso_plus(s, problem, evaluations(5003), 5);
    CHECK(on.evaluations == 5003);  // the run's budget, exactly
    CHECK(on.report.local_search_evaluations > 0);
    CHECK(on.report.local_search_successes > 0);
    CHECK(on.report.swarm_evaluations + on.report.local_search_evaluations == on.evaluations);
    CHECK(on.report.global_best == on.run_best);

    s.local_search_every = 0;
    const Outcome off = run_spso_plus(s, problem, evaluations(5003), 5);
    CHECK(off.report.local_search_evaluations == 0);
    CHECK(off.report.swarm_evaluations == 5003);
}

TEST_CASE("spso-plus: opposition-based start evaluates the population and its opposite",
          "[algorithms][spso-plus]") {
    const AnyProblem problem = ShiftedSphere(4);
    SpsoPlus::Settings s = plain(25);
    s.opposition = true;
    const Outcome on = run_spso_plus(s, problem, evaluations(2000), 2);
    CHECK(on.initial_evaluations == 50);
    s.opposition = false;
    const Outcome off = run_spso_plus(s, problem, evaluations(2000), 2);
    CHECK(off.initial_evaluations == 25);
}

TEST_CASE("spso-plus: sub-swarms, topologies and their errors", "[algorithms][spso-plus]") {
    const AnyProblem problem = ShiftedSphere(10);
    SECTION("each setting changes the search and still converges") {
        SpsoPlus::Settings base = plain(40);
        base.inertia = 0.7298;
        base.inertia_damping = 1.0;
        base.c1 = base.c2 = 1.49618;
        std::vector<SpsoPlus::Settings> variants(4, base);
        variants[1].swarms = 4;
        variants[2].topology = SpsoPlus::Topology::ring;
        variants[3].topology = SpsoPlus::Topology::von_neumann;
        std::vector<Vector> bests;
        for (const auto& v : variants) {
            const Outcome o = run_spso_plus(v, problem, evaluations(40000), 1);
            INFO("swarms " << v.swarms << " topology " << int(v.topology));
            CHECK(o.run_best.cost < 1e-3);
            bests.push_back(o.run_best_genotype);
        }
        for (std::size_t k = 1; k < bests.size(); ++k)
            CHECK(bests[k] != bests[0]);
    }
    SECTION("more swarms than particles: one per particle") {
        SpsoPlus::Settings s = plain(4);
        s.swarms = 9;
        const Outcome o = run_spso_plus(s, problem, evaluations(400), 1);
        CHECK(o.evaluations == 400);
    }
    SECTION("bad settings are named") {
        SpsoPlus::Settings s = plain(10);
        s.swarms = 2;
        s.topology = SpsoPlus::Topology::ring;
        CHECK_THROWS_WITH(SpsoPlus(s), Catch::Contains("swarms > 1 needs topology: global"));
        s = plain(1);
        CHECK_THROWS_WITH(SpsoPlus(s), Catch::Contains("population must be at least 2"));
        s = plain(10);
        s.swarms = 0;
        CHECK_THROWS_WITH(SpsoPlus(s), Catch::Contains("swarms must be at least 1"));
    }
}

TEST_CASE("spso-plus: the linear inertia schedule changes the search", "[algorithms][spso-plus]") {
    const AnyProblem problem = ShiftedSphere(5);
    SpsoPlus::Settings s = plain(20);
    const Outcome damped = run_spso_plus(s, problem, evaluations(4000), 4);
    s.inertia_schedule = SpsoPlus::Inertia::linear;
    s.inertia = 0.9;
    s.inertia_end = 0.4;
    const Outcome linear = run_spso_plus(s, problem, evaluations(4000), 4);
    CHECK(linear.run_best_genotype != damped.run_best_genotype);
    CHECK(linear.run_best.cost < 1e-2);
}

TEST_CASE("spso-plus: time-varying acceleration moves c1 and c2 from their start to their end",
          "[algorithms][spso-plus]") {
    const AnyProblem problem = ShiftedSphere(5);
    SpsoPlus::Settings s = plain(20);
    const Outcome constant = run_spso_plus(s, problem, evaluations(4000), 6);
    s.time_varying_acceleration = true;
    SECTION("ends equal to the starts: the constant coefficients, number for number") {
        s.c1_end = s.c1;
        s.c2_end = s.c2;
        const Outcome same = run_spso_plus(s, problem, evaluations(4000), 6);
        CHECK(same.run_best_genotype == constant.run_best_genotype);
        CHECK(same.run_best.cost == constant.run_best.cost);
    }
    SECTION("the cognitive pull first, the social one later: another search that converges") {
        s.c1 = 2.5;
        s.c2 = 0.5;
        s.c1_end = 0.5;
        s.c2_end = 2.5;
        const Outcome varying = run_spso_plus(s, problem, evaluations(4000), 6);
        CHECK(varying.run_best_genotype != constant.run_best_genotype);
        CHECK(varying.run_best.cost < 1e-2);
    }
}

TEST_CASE("spso-plus: the swarm shrinks to population_end within the same budget",
          "[algorithms][spso-plus]") {
    const AnyProblem problem = ShiftedSphere(5);
    SpsoPlus::Settings s = plain(40);
    const Outcome kept = run_spso_plus(s, problem, evaluations(8000), 9);
    CHECK(kept.report.removed_particles == 0);
    CHECK(kept.iterations == (8000 - 40) / 40);

    s.population_end = 10;
    const Outcome shrunk = run_spso_plus(s, problem, evaluations(8000), 9);
    CHECK(shrunk.evaluations == 8000);  // exactly the budget
    CHECK(shrunk.report.swarm_evaluations == 8000);
    CHECK(shrunk.report.removed_particles == 30);
    // Fewer particles per iteration late in the run: more iterations for the same evaluations.
    // The size falls linearly in the evaluations spent, N(f) = 40 - 30 f, so the 7960 after the
    // initial population make 7960 * ln(4) / 30 = 368 iterations instead of 199.
    CHECK(shrunk.iterations >= 363);
    CHECK(shrunk.iterations <= 373);
    CHECK(shrunk.report.global_best == shrunk.run_best);

    SECTION("with sub-swarms, each keeps particles until the merge") {
        s.swarms = 4;
        s.merge_at = 1.0;  // never merged: every sub-swarm must survive to the end
        const Outcome o = run_spso_plus(s, problem, evaluations(8000), 9);
        CHECK(o.evaluations == 8000);
        CHECK(o.report.removed_particles == 30);
        CHECK(o.report.global_best == o.run_best);
    }
    SECTION("population_end at or above population: the population stays, number for number") {
        s.population_end = 40;
        const Outcome same = run_spso_plus(s, problem, evaluations(8000), 9);
        CHECK(same.report.removed_particles == 0);
        CHECK(same.run_best_genotype == kept.run_best_genotype);
        s.population_end = 400;
        CHECK(run_spso_plus(s, problem, evaluations(8000), 9).run_best_genotype ==
              kept.run_best_genotype);
    }
    SECTION("with restarts, only the particles left are drawn afresh, in the budget") {
        s.restart_after = 3;
        s.restart_tolerance = 0.5;
        const Outcome o = run_spso_plus(s, problem, evaluations(8000), 9);
        CHECK(o.report.restarts > 0);
        CHECK(o.evaluations == 8000);
        CHECK(o.report.swarm_evaluations == 8000);
        CHECK(o.report.global_best == o.run_best);
    }
}

TEST_CASE("spso-plus: the polish spends the run's last fraction from the global best",
          "[algorithms][spso-plus]") {
    const AnyProblem problem = ShiftedSphere(6);
    SpsoPlus::Settings s = plain(20);
    // A swarm that converges slowly (constant inertia 0.9), on a budget too short for it.
    s.inertia_damping = 1.0;
    s.inertia = 0.9;
    const Outcome off = run_spso_plus(s, problem, evaluations(2010), 12);
    CHECK(off.report.polish_evaluations == 0);
    CHECK(off.run_best.cost > 1e-3);

    s.polish = 0.25;
    s.polish_step = 0.01;
    const Outcome on = run_spso_plus(s, problem, evaluations(2010), 12);
    CHECK(on.evaluations == 2010);  // exactly the budget
    CHECK(on.report.swarm_evaluations + on.report.polish_evaluations == on.evaluations);
    // It starts at the first iteration boundary past 75 % of the 1990 evaluations after the
    // initial population (iteration 75, 1500 spent), so it gets the last quarter less at most
    // one iteration (20 evaluations).
    CHECK(on.report.polish_evaluations == 490);
    CHECK(on.report.polish_successes > 0);
    CHECK(on.report.global_best == on.run_best);
    // On the sphere the (1+1)-CMA-ES's quarter does better than the swarm's.
    CHECK(on.run_best.cost < off.run_best.cost);

    SECTION("a run limited by iterations: the polish takes the last iterations") {
        const Outcome it = run_spso_plus(s, problem, iterations(100), 12);
        CHECK(it.iterations == 100);
        CHECK(it.report.polish_evaluations == 25 * 20);
        CHECK(it.report.global_best == it.run_best);
    }
    SECTION("nothing to polish while every solution is infeasible: the swarm goes on") {
        const AnyProblem infinite = InfiniteEverywhere(6);
        const Outcome o = run_spso_plus(s, infinite, evaluations(3000), 12);
        CHECK(o.evaluations == 3000);
        CHECK(o.report.polish_evaluations == 0);
        CHECK(o.report.swarm_evaluations == 3000);
    }
}

TEST_CASE("spso-plus: bad values of the new parameters are refused with their names",
          "[algorithms][spso-plus]") {
    CHECK_THROWS_WITH(make_algorithm("spso-plus", {{"population_end", std::int64_t(1)}}),
                      Catch::Contains("population_end"));
    CHECK_THROWS_WITH(make_algorithm("spso-plus", {{"population_end", std::int64_t(-5)}}),
                      Catch::Contains("population_end"));
    CHECK_THROWS_WITH(make_algorithm("spso-plus", {{"polish", 0.95}}), Catch::Contains("polish"));
    CHECK_THROWS_WITH(make_algorithm("spso-plus", {{"polish_step", 0.0}}),
                      Catch::Contains("polish_step"));
    CHECK_THROWS_WITH(make_algorithm("spso-plus", {{"acceleration", std::string("sometimes")}}),
                      Catch::Contains("acceleration"));
    CHECK_THROWS_WITH(make_algorithm("spso-plus", {{"c2_end", -1.0}}), Catch::Contains("c2_end"));
    CHECK_NOTHROW(make_algorithm("spso-plus", {{"population_end", std::int64_t(0)}}));
}

TEST_CASE(
    "spso-plus on a shifted sphere, D = 10: the decoupled periodic chain reaches the "
    "optimum, the paper's chain does not",
    "[algorithms][spso-plus][spherical]") {
    // The optimum's five 2-d points alternate between (-4, -4) and (4, 4): consecutive points
    // 11.3 apart, farther than the longest free step (half the diagonal of [-5, 5]^2, 7.07), so
    // the paper's chain, which builds each point from the one before, cannot reach it (as on the
    // shifted 30-d sphere of benchmark-functions.yaml); each point is 5.66 from the centre, so
    // the decoupled chain can.
    const SpsoPlus::Settings s = settings_for_functions();
    Vector optimum(10);
    for (Eigen::Index i = 0; i < 10; ++i)
        optimum[i] = (i / 2) % 2 == 0 ? -4.0 : 4.0;
    const AnyProblem problem = ShiftedSphere(10, optimum);
    ParameterSet decoupled = default_parameters(test_registry().encoding("spherical-chain").info);
    decoupled.set("chain_length", std::int64_t(1));
    decoupled.set("azimuth", std::string("periodic"));
    const AnyEncoding old_chain = make_encoding(test_registry(), "spherical-chain", problem);
    const AnyEncoding new_chain =
        make_encoding(test_registry(), "spherical-chain", decoupled, problem);
    REQUIRE(new_chain.periodic_coordinates().size() == 5);  // five 2-d points, one azimuth each
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
        INFO("seed " << seed);
        auto best = [&](const AnyEncoding& e) {
            // check_bounds: every genotype the swarm asks for, wrapped or not, is in the box.
            Run run(problem, e, evaluations(20000), seed, {}, RunOptions{.check_bounds = true});
            SpsoPlus(s).optimize_with_report(run);
            return run.best().value;
        };
        CHECK(best(new_chain) < 1e-8);
        CHECK(best(old_chain) > 1e-4);
    }
}

TEST_CASE(
    "spso (the paper's PSO) wraps periodic coordinates: with the decoupled periodic chain it "
    "reaches the optimum, and the wrap is what it runs",
    "[algorithms][spherical]") {
    // The sphere of the test above; the settings of beyond-the-paper-spherical.yaml's spso rows.
    algorithms::Pso::Settings s;
    s.population = 50;
    s.inertia = 0.7298;
    s.inertia_damping = 1.0;
    s.c1 = s.c2 = 1.49618;
    Vector optimum(10);
    for (Eigen::Index i = 0; i < 10; ++i)
        optimum[i] = (i / 2) % 2 == 0 ? -4.0 : 4.0;
    const AnyProblem problem = ShiftedSphere(10, optimum);
    auto chain = [&](bool periodic) {
        ParameterSet p = default_parameters(test_registry().encoding("spherical-chain").info);
        p.set("chain_length", std::int64_t(1));
        p.set("length", std::string("to-box-edge"));
        if (periodic)
            p.set("azimuth", std::string("periodic"));
        else
            p.set("azimuth_limit", 3.141592653589793);  // the same one turn, as an interval
        return make_encoding(test_registry(), "spherical-chain", p, problem);
    };
    const AnyEncoding periodic = chain(true), interval = chain(false);
    REQUIRE(periodic.periodic_coordinates().size() == 5);
    REQUIRE(interval.periodic_coordinates().empty());
    // Both decode a genotype alike over the same box: only the optimizer's treatment of the
    // azimuth differs.
    REQUIRE(periodic.genotype_bounds().lower.isApprox(interval.genotype_bounds().lower));
    std::size_t solved = 0, same_search = 0;
    for (const std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
        INFO("seed " << seed);
        // check_bounds: every genotype the swarm asks for, wrapped or not, is in the box.
        auto run_with = [&](const AnyEncoding& e) {
            Run run(problem, e, evaluations(20000), seed, {}, RunOptions{.check_bounds = true});
            algorithms::Pso(s).optimize(run);
            return run.best();
        };
        const Fitness wrapped = run_with(periodic), clamped = run_with(interval);
        solved += wrapped.value < 1e-8;
        same_search += wrapped.value == clamped.value;
    }
    CHECK(solved == 5);
    CHECK(same_search < 5);  // were the azimuths clamped, the two runs would be the same
}

namespace {

// sum_i 10^(6 i / (D-1)) z_i^2 with z = R (x - c): the rotated ellipsoid (condition 1e6) on
// [-5, 5]^D, minimum 0 at c. R is the Q of a QR factorisation of a fixed integer matrix, so
// every axis of the ellipsoid is oblique to every coordinate.
struct RotatedEllipsoid {
    Bounds box;
    Vector centre;
    Matrix rotation;
    Vector weights;

    explicit RotatedEllipsoid(std::size_t dimension) : box(Bounds::uniform(dimension, -5.0, 5.0)) {
        const auto n = Eigen::Index(dimension);
        centre.resize(n);
        weights.resize(n);
        Matrix m(n, n);
        for (Eigen::Index i = 0; i < n; ++i) {
            centre[i] = 3.5 - 0.9 * double(i);  // near the faces at both ends
            weights[i] = vector_math::exp(std::numbers::ln10 * 6.0 * double(i) / double(n - 1));
            for (Eigen::Index j = 0; j < n; ++j)
                m(i, j) = double((i * 13 + j * 7 + i * j) % 11) - 5.0;
        }
        rotation = Eigen::HouseholderQR<Matrix>(m).householderQ();
    }
    std::string name() const { return "rotated-ellipsoid"; }
    std::size_t dimension() const { return box.size(); }
    const Bounds& bounds() const { return box; }
    double evaluate(std::span<const double> x) const {
        const Vector z =
            rotation * (Eigen::Map<const Vector>(x.data(), Eigen::Index(x.size())) - centre);
        return (weights.array() * z.array().square()).sum();
    }
};

// The decoupled spherical encodings of configs/experiments/beyond-the-paper-spherical.yaml.
AnyEncoding decoupled_chain(const AnyProblem& problem) {
    ParameterSet p = default_parameters(test_registry().encoding("spherical-chain").info);
    p.set("chain_length", std::int64_t(1));
    p.set("azimuth", std::string("periodic"));
    p.set("length", std::string("to-box-edge"));
    return make_encoding(test_registry(), "spherical-chain", p, problem);
}
AnyEncoding polar_pairs(const AnyProblem& problem) {
    ParameterSet p = default_parameters(test_registry().encoding("hyperspherical").info);
    p.set("block_size", std::int64_t(2));
    p.set("azimuth", std::string("periodic"));
    p.set("length", std::string("to-box-edge"));
    return make_encoding(test_registry(), "hyperspherical", p, problem);
}

// The same with 30 % of the run polished, as the polish_space rows.
SpsoPlus::Settings for_functions() {
    SpsoPlus::Settings s = settings_for_functions();
    s.polish = 0.3;
    return s;
}

// An encoding without encode(): polish_space decision cannot use it.
struct DecodeOnly {
    Bounds box;
    std::string name() const { return "decode-only"; }
    const Bounds& genotype_bounds() const { return box; }
    std::size_t decision_dimension() const { return box.size(); }
    std::string repair_rule() const { return "none: the genotype is the decision vector"; }
    void decode(std::span<const double> g, std::span<double> x) const {
        std::copy(g.begin(), g.end(), x.begin());
    }
};

}  // namespace

TEST_CASE(
    "spso-plus polish_space: the decoupled spherical encodings give back every point of the box, "
    "so the polish can search the problem's coordinates through them",
    "[algorithms][spso-plus][spherical]") {
    // 2-d points (D = 8) and 3-d points (D = 9) for the chain, polar pairs with an odd block.
    for (const std::size_t dimension : {8u, 9u}) {
        const AnyProblem problem = ShiftedSphere(dimension);
        for (const AnyEncoding& encoding : {decoupled_chain(problem), polar_pairs(problem)}) {
            INFO(encoding.name() << ", D = " << dimension);
            REQUIRE(encoding.can_encode());
            Random rng(5);
            const auto n = Eigen::Index(dimension);
            Vector x(n), back(n), g(encoding.genotype_bounds().lower.size());
            for (int trial = 0; trial < 200; ++trial) {
                for (Eigen::Index d = 0; d < x.size(); ++d)
                    // a quarter of the coordinates on a face, where the lengths are 1
                    x[d] = rng.uniform() < 0.25 ? (rng.uniform() < 0.5 ? -5.0 : 5.0)
                                                : rng.uniform(-5.0, 5.0);
                encoding.encode(std::span<const double>(x.data(), std::size_t(x.size())),
                                std::span<double>(g.data(), std::size_t(g.size())));
                CHECK(encoding.genotype_bounds().contains(
                    std::span<const double>(g.data(), std::size_t(g.size()))));
                encoding.decode(std::span<const double>(g.data(), std::size_t(g.size())),
                                std::span<double>(back.data(), std::size_t(back.size())));
                CHECK((back - x).cwiseAbs().maxCoeff() < 1e-12);
            }
        }
    }
}

TEST_CASE(
    "spso-plus polish_space: decision reaches a rotated ellipsoid's optimum through the "
    "spherical encodings, where the polish in spherical coordinates does not",
    "[algorithms][spso-plus][spherical]") {
    // D = 9: 3-d points for the chain, four polar pairs and a last coordinate for the other.
    const AnyProblem problem = RotatedEllipsoid(9);
    SpsoPlus::Settings s = for_functions();
    for (const AnyEncoding& encoding : {decoupled_chain(problem), polar_pairs(problem)}) {
        for (const std::uint64_t seed : {1u, 2u, 3u}) {
            INFO(encoding.name() << ", seed " << seed);
            auto best = [&](SpsoPlus::PolishSpace space) {
                s.polish_space = space;
                // check_bounds: every genotype the polish encodes lies in the genotype box.
                Run run(problem, encoding, evaluations(40000), seed, {},
                        RunOptions{.check_bounds = true});
                const SpsoPlus::Report report = SpsoPlus(s).optimize_with_report(run);
                // The polish's evaluations are the run's, and its best is the run's best.
                CHECK(report.swarm_evaluations + report.polish_evaluations == run.evaluations());
                CHECK(report.polish_evaluations > 10000);
                CHECK(report.global_best == run.best());
                return run.best().value;
            };
            CHECK(best(SpsoPlus::PolishSpace::decision) < 1e-8);
            CHECK(best(SpsoPlus::PolishSpace::genotype) > 1e-4);
        }
    }
}

TEST_CASE("spso-plus polish_space: the default is the genotype, and decision changes the search",
          "[algorithms][spso-plus]") {
    CHECK(SpsoPlus::Settings().polish_space == SpsoPlus::PolishSpace::genotype);
    CHECK(make_algorithm("spso-plus").extract<SpsoPlus>()->settings().polish_space ==
          SpsoPlus::PolishSpace::genotype);
    CHECK(make_algorithm("spso-plus", {{"polish_space", std::string("decision")}})
              .extract<SpsoPlus>()
              ->settings()
              .polish_space == SpsoPlus::PolishSpace::decision);
    // The same run with the setting left out and given as genotype, then as decision.
    const AnyProblem problem = ShiftedSphere(8);
    SpsoPlus::Settings s = plain(20);
    s.polish = 0.25;
    SpsoPlus::Settings genotype = s, decision = s;
    genotype.polish_space = SpsoPlus::PolishSpace::genotype;
    decision.polish_space = SpsoPlus::PolishSpace::decision;
    const Outcome left_out = run_spso_plus(s, problem, evaluations(3000), 4, "spherical-chain");
    const Outcome given = run_spso_plus(genotype, problem, evaluations(3000), 4, "spherical-chain");
    const Outcome other = run_spso_plus(decision, problem, evaluations(3000), 4, "spherical-chain");
    CHECK(left_out.run_best_genotype == given.run_best_genotype);
    CHECK(other.run_best_genotype != given.run_best_genotype);
    CHECK(other.report.polish_evaluations == given.report.polish_evaluations);
}

TEST_CASE("spso-plus polish_space: bad values and encodings that cannot encode are refused",
          "[algorithms][spso-plus]") {
    CHECK_THROWS_WITH(make_algorithm("spso-plus", {{"polish_space", std::string("cartesian")}}),
                      Catch::Contains("polish_space"));
    const AnyProblem problem = ShiftedSphere(4);
    const AnyEncoding decode_only = DecodeOnly{Bounds::uniform(4, -5.0, 5.0)};
    REQUIRE_FALSE(decode_only.can_encode());
    SpsoPlus::Settings s = plain(10);
    s.polish = 0.2;
    s.polish_space = SpsoPlus::PolishSpace::decision;
    Run run(problem, decode_only, evaluations(500), 1);
    CHECK_THROWS_AS(SpsoPlus(s).optimize(run), ConfigError);
    Run again(problem, decode_only, evaluations(500), 1);
    CHECK_THROWS_WITH(SpsoPlus(s).optimize(again),
                      Catch::Contains("polish_space") && Catch::Contains("decode-only"));
    // In the genotype the same encoding is fine.
    s.polish_space = SpsoPlus::PolishSpace::genotype;
    Run genotype(problem, decode_only, evaluations(500), 1);
    CHECK_NOTHROW(SpsoPlus(s).optimize(genotype));
}
