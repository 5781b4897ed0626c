// spso-plus (algorithms/include/starling/algorithms/spso_plus.hpp): each mechanism's switch does
// what it says, observed through the optimizer's report and the run's own counters. The
// registry-driven contract tests (test_run_contract.cpp) cover its Run contract.

#include "algorithm_testing.hpp"

#include "starling/algorithms/pso.hpp"
#include "starling/algorithms/spso_plus.hpp"
#include "starling/core/error.hpp"

#include <catch2/catch.hpp>

using namespace starling;
using namespace starling::testing;
using algorithms::SpsoPlus;

namespace {

// Every mechanism off: one swarm, global best, damped inertia, no opposition, restart or local
// search.
SpsoPlus::Settings plain(std::size_t population) {
    SpsoPlus::Settings s;
    s.population = population;
    s.swarms = 1;
    s.opposition = false;
    s.inertia_schedule = SpsoPlus::Inertia::damped;
    return s;
}

struct Outcome {
    SpsoPlus::Report report;
    Fitness run_best;
    Vector run_best_genotype;
    std::uint64_t evaluations = 0;
    std::uint64_t initial_evaluations = 0;  // counted at the end of the initial population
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
    out.initial_evaluations = initial.evaluations;
    return out;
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
    SpsoPlus::Settings s;  // the defaults: sub-swarms and opposition on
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
