// pagmo's algorithms as starling optimizers.
#include "starling/pagmo/pagmo_optimizer.hpp"

#include "bridge_fixture.hpp"

#include <catch2/catch.hpp>

using namespace starling;
using namespace starling::testing;
using starling::pagmo_bridge::pagmo_algorithm_names;

TEST_CASE("every bridged algorithm is registered under its pagmo- name") {
    const auto names = pagmo_algorithm_names();
    for (const char* expected :
         {"pagmo-pso", "pagmo-pso-gen", "pagmo-de", "pagmo-sade", "pagmo-de1220",
          "pagmo-bee-colony", "pagmo-sga", "pagmo-cmaes", "pagmo-xnes", "pagmo-gwo", "pagmo-ihs"}) {
        CHECK(std::find(names.begin(), names.end(), expected) != names.end());
        CHECK(bridge_registry().find_algorithm(expected) != nullptr);
    }
}

TEST_CASE("pagmo-de minimises a 5-D sphere within 10000 evaluations") {
    const AnyProblem sphere = Sphere(5);
    const RunResult result = run_bridged(sphere, make_algorithm("pagmo-de"), evaluations(10000), 1);
    CHECK(result.best_fitness < 1e-6);
    CHECK(result.evaluations == 10000);
}

TEST_CASE("pagmo-cmaes minimises a 5-D sphere within 3000 evaluations") {
    const AnyProblem sphere = Sphere(5);
    const RunResult result =
        run_bridged(sphere, make_algorithm("pagmo-cmaes"), evaluations(3000), 1);
    // pagmo's default ftol (1e-6, absolute) ends a descent once the generation is that flat.
    CHECK(result.best_fitness < 1e-6);
}

TEST_CASE("pagmo-cmaes keeps its search inside the box (force_bounds)") {
    // With force_bounds = false the bridge evaluates out-of-box samples at their projection;
    // on this ellipsoid the mean then drifted past the boundary along a cheap coordinate, where
    // the projected fitness is flat, and stayed there (errors 1e5-1e7). Clamping inside pagmo,
    // the bridge's default, keeps the distribution in the box. (pagmo's xnes updates from the
    // unclamped draws, so clamping does not help it: docs/pagmo.md.)
    const AnyProblem ellipsoid = Ellipsoid(10);
    for (std::uint64_t seed : {1, 2, 3}) {
        INFO("seed " << seed);
        const RunResult result =
            run_bridged(ellipsoid, make_algorithm("pagmo-cmaes"), evaluations(30000), seed);
        CHECK(result.best_fitness < 1e-6);
    }
}

TEST_CASE("every bridged algorithm spends exactly the evaluation budget, inside the box") {
    const AnyProblem sphere = Sphere(4);
    for (const auto& name : pagmo_algorithm_names()) {
        INFO(name);
        // 1037 is no multiple of any population or generation size.
        const RunResult result = run_bridged(sphere, make_algorithm(name), evaluations(1037), 3);
        CHECK(result.evaluations == 1037);
        CHECK(result.stop_reason == StopReason::evaluations);
        REQUIRE(!result.trace.empty());
        CHECK(result.trace.back().evaluations == 1037);
        CHECK(result.trace.back().best_fitness == result.best_fitness);
        CHECK(result.best_fitness < 4 * 25.0);  // better than the worst corner
    }
}

TEST_CASE("same seed, same run, another seed, another run") {
    const AnyProblem sphere = Sphere(3);
    for (const auto& name : pagmo_algorithm_names()) {
        INFO(name);
        const AnyOptimizer optimizer = make_algorithm(name);
        const RunResult a = run_bridged(sphere, optimizer, evaluations(600), 11);
        const RunResult b = run_bridged(sphere, optimizer, evaluations(600), 11);
        const RunResult c = run_bridged(sphere, optimizer, evaluations(600), 12);
        CHECK(a.best_fitness == b.best_fitness);
        CHECK(a.best_genotype == b.best_genotype);
        REQUIRE(a.trace.size() == b.trace.size());
        for (std::size_t i = 0; i < a.trace.size(); ++i)
            CHECK(a.trace[i].best_fitness == b.trace[i].best_fitness);
        CHECK(a.best_fitness != c.best_fitness);
    }
}

TEST_CASE("an iteration is one pagmo generation (an IHS iteration: population generations)") {
    const AnyProblem sphere = Sphere(3);
    struct Case {
        const char* name;
        std::uint64_t population;
        std::uint64_t per_iteration;
    };
    for (const Case& c :
         {Case{"pagmo-de", 50, 50}, Case{"pagmo-sga", 50, 50}, Case{"pagmo-pso", 50, 50},
          Case{"pagmo-gwo", 50, 50}, Case{"pagmo-bee-colony", 20, 40}, Case{"pagmo-ihs", 50, 50}}) {
        INFO(c.name);
        const RunResult result = run_bridged(sphere, make_algorithm(c.name), iterations(7), 5);
        CHECK(result.iterations == 7);
        CHECK(result.evaluations == c.population + 7 * c.per_iteration);
        CHECK(result.trace.size() == 8);  // iteration 0 (the initial population) and 7 more
    }
}

TEST_CASE("a whole-run algorithm plans its schedule from the budget, or from 'generations'") {
    const AnyProblem sphere = Sphere(3);
    Termination target_only;
    target_only.target = -1.0;
    CHECK_THROWS_WITH(run_bridged(sphere, make_algorithm("pagmo-gwo"), target_only, 1),
                      Catch::Contains("'generations'"));
    // Two schedules of 6 generations, cut by the 10-iteration limit.
    const RunResult result = run_bridged(
        sphere, make_algorithm("pagmo-gwo", {{"generations", std::int64_t(6)}}), iterations(10), 1);
    CHECK(result.iterations == 10);
    CHECK(result.evaluations == 50 + 10 * 50);
}

TEST_CASE("a budget smaller than the population ends the run in its initialisation") {
    const AnyProblem sphere = Sphere(3);
    const RunResult result = run_bridged(sphere, make_algorithm("pagmo-de"), evaluations(30), 1);
    CHECK(result.evaluations == 30);
    CHECK(result.iterations == 0);
}

TEST_CASE("parameters pagmo would reject are refused with the parameter named") {
    auto message = [](const std::string& name, const std::map<std::string, ParameterValue>& p) {
        try {
            make_algorithm(name, p);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    CHECK_THAT(
        message("pagmo-sga", {{"crossover", std::string("sbx")}, {"population", std::int64_t(51)}}),
        Catch::Contains("population") && Catch::Contains("even"));
    CHECK_THAT(message("pagmo-sga", {{"param_s", std::int64_t(60)}}), Catch::Contains("param_s"));
    CHECK_THAT(message("pagmo-cmaes", {{"population", std::int64_t(3)}}),
               Catch::Contains("population") && Catch::Contains("at least 5"));
    CHECK_THAT(message("pagmo-de1220", {{"allowed_variants", std::vector<double>{2, 19}}}),
               Catch::Contains("allowed_variants"));
    CHECK_THAT(message("pagmo-cmaes", {{"cc", -0.5}}),
               Catch::Contains("pagmo-cmaes") && Catch::Contains("cc"));
    CHECK_THAT(message("pagmo-ihs", {{"ppar_min", 0.9}, {"ppar_max", 0.5}}),
               Catch::Contains("ppar_min"));
    CHECK_THROWS_WITH(pagmo_bridge::PagmoOptimizer("pagmo-nothing", ParameterSet{}),
                      Catch::Contains("pagmo-de"));
}
