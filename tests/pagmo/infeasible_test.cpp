// Infinite (infeasible) and flat costs must not stall pagmo's algorithms run through the bridge.
#include "starling/pagmo/pagmo_optimizer.hpp"
#include "starling/pagmo/problem_adapter.hpp"

#include "bridge_fixture.hpp"

#include <catch2/catch.hpp>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

using namespace starling;
using namespace starling::testing;
using starling::pagmo_bridge::StarlingUdp;

namespace {

// How many evaluations pagmo's algorithm makes when asked for 100 generations on its own.
template <class Algorithm>
std::uint64_t evaluations_of_a_plain_pagmo_run(const AnyProblem& problem, Algorithm algorithm,
                                               unsigned population_size) {
    const StarlingUdp udp(problem, cartesian_for(problem));
    pagmo::population population{pagmo::problem{udp}, population_size, 1u};
    population = pagmo::algorithm{algorithm}.evolve(population);
    return udp.evaluations();
}

}  // namespace

TEST_CASE("on its own, pagmo stops after one generation (or none) when all costs are equal") {
    // The hazard the bridge handles: asked for 100 generations, pagmo's DE family sees best and
    // worst individual flat (the same +inf or the same penalty) and quits after the first, and
    // CMA-ES quits before evaluating anything.
    const AnyProblem infinite = AllInfinite(3);
    const AnyProblem plateau = Plateau(3);
    CHECK(evaluations_of_a_plain_pagmo_run(infinite, pagmo::de(100u), 20) == 20 + 20);
    CHECK(evaluations_of_a_plain_pagmo_run(infinite, pagmo::sade(100u), 20) == 20 + 20);
    CHECK(evaluations_of_a_plain_pagmo_run(plateau, pagmo::de(100u), 20) == 20 + 20);
    CHECK(evaluations_of_a_plain_pagmo_run(plateau, pagmo::cmaes(100u), 10) == 10);
}

TEST_CASE("through the bridge, an all-infinite problem gets every iteration the budget allows") {
    const AnyProblem infinite = AllInfinite(3);
    struct Case {
        const char* name;
        std::uint64_t population;     // the initial evaluations
        std::uint64_t per_iteration;  // evaluations per iteration
    };
    // cmaes and xnes at D = 3: lambda = 4 + floor(3 ln 3) = 7.
    for (const Case& c :
         {Case{"pagmo-de", 50, 50}, Case{"pagmo-sade", 50, 50}, Case{"pagmo-de1220", 50, 50},
          Case{"pagmo-sga", 50, 50}, Case{"pagmo-cmaes", 7, 7}, Case{"pagmo-xnes", 7, 7},
          Case{"pagmo-pso", 50, 50}, Case{"pagmo-pso-gen", 50, 50}, Case{"pagmo-gwo", 50, 50},
          Case{"pagmo-bee-colony", 20, 40}, Case{"pagmo-ihs", 50, 50}}) {
        INFO(c.name);
        const std::uint64_t budget = c.population + 30 * c.per_iteration;
        const RunResult result =
            run_bridged(infinite, make_algorithm(c.name), evaluations(budget), 2);
        CHECK(result.iterations == 30);
        CHECK(result.evaluations == budget);
        CHECK(result.stop_reason == StopReason::evaluations);
        CHECK(result.best_fitness == std::numeric_limits<double>::infinity());
    }
}

TEST_CASE("on a plateau, DE keeps iterating and CMA-ES / xNES restart instead of stalling") {
    const AnyProblem plateau = Plateau(3);
    const RunResult de = run_bridged(plateau, make_algorithm("pagmo-de"), evaluations(50 * 31), 2);
    CHECK(de.iterations == 30);
    for (const char* name : {"pagmo-cmaes", "pagmo-xnes"}) {
        INFO(name);
        // Every generation is flat, so each iteration is a generation (7 evaluations) and a
        // restart (7 more).
        const RunResult restarted =
            run_bridged(plateau, make_algorithm(name), evaluations(7 + 30 * 14), 2);
        CHECK(restarted.iterations == 30);
        CHECK(restarted.evaluations == 7 + 30 * 14);
        // Without restarts the run ends at the first flat generation, as pagmo itself would.
        const RunResult stopped =
            run_bridged(plateau, make_algorithm(name, {{"restart", false}}), evaluations(1000), 2);
        CHECK(stopped.stop_reason == StopReason::optimizer);
        CHECK(stopped.iterations == 1);
        CHECK(stopped.evaluations == 14);
    }
}
