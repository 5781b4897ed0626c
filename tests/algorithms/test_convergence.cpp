// How well the optimizers search, in two kinds of test.
//  - A floor every algorithm the registry holds must reach, at the small settings its
//    parameter specs call for (contract_checks.hpp): an algorithm added later is held to it
//    without editing this file.
//  - Each built-in algorithm's own, tighter claim: a stated tolerance on a 10-dimensional
//    sphere shifted off the box centre, within a stated evaluation budget, for every one of five
//    seeds. Budgets and tolerances leave a margin of at least a hundredfold over the worst of 20
//    seeds we measured. These name their algorithms because each states what that algorithm
//    achieves; an algorithm without a claim here is still held to the floor.

#include "contract_checks.hpp"
#include "corner_problem.hpp"

#include <catch2/catch.hpp>

using namespace starling;
using namespace starling::testing;

namespace {

struct Claim {
    std::string algorithm;
    Overrides parameters;
    std::uint64_t budget;
    double tolerance;
};

}  // namespace

TEST_CASE("every registered optimizer gets near a shifted sphere's optimum, D = 10",
          "[algorithms][convergence]") {
    // Random search ends near 10 here; the floor asks for a hundredfold better.
    const std::string name = GENERATE(from_range(registered_algorithms()));
    const AnyOptimizer optimizer =
        make_algorithm(name, small_settings(test_registry().algorithm(name).info, 40));
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        INFO(name << " seed " << seed);
        const RunResult r = run_checked(ShiftedSphere(10), optimizer, evaluations(20000), seed);
        CHECK(r.best_fitness <= 1e-1);
    }
}

TEST_CASE("each optimizer converges on a shifted sphere as it claims, D = 10",
          "[algorithms][convergence]") {
    const Claim c = GENERATE(Claim{"pso", {{"population", std::int64_t(40)}}, 20000, 1e-2},
                             Claim{"qpso", {{"population", std::int64_t(40)}}, 20000, 1e-6},
                             Claim{"ga", {{"population", std::int64_t(60)}}, 20000, 1e-2},
                             Claim{"de", {{"population", std::int64_t(40)}}, 20000, 1e-10},
                             Claim{"abc", {{"population", std::int64_t(20)}}, 20000, 1e-10},
                             Claim{"cmaes", {}, 20000, 1e-10}, Claim{"lshade", {}, 20000, 1e-10});
    const AnyProblem problem = ShiftedSphere(10);
    const AnyOptimizer optimizer = make_algorithm(c.algorithm, c.parameters);
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        INFO(c.algorithm << " seed " << seed);
        const RunResult r = run_checked(problem, optimizer, evaluations(c.budget), seed);
        CHECK(r.best_fitness <= c.tolerance);
        CHECK(r.evaluations <= c.budget);
    }
}

TEST_CASE("each optimizer finds the feasible optimum of a half-infeasible sphere as it claims",
          "[algorithms][convergence][infinite]") {
    // x_0 < 0 costs +inf: about half of every random population is infeasible.
    const Claim c = GENERATE(Claim{"pso", {{"population", std::int64_t(40)}}, 20000, 1e-1},
                             Claim{"qpso", {{"population", std::int64_t(40)}}, 20000, 1e-4},
                             Claim{"ga", {{"population", std::int64_t(60)}}, 20000, 1e-1},
                             Claim{"de", {{"population", std::int64_t(40)}}, 20000, 1e-8},
                             Claim{"abc", {{"population", std::int64_t(20)}}, 20000, 1e-8},
                             Claim{"cmaes", {}, 20000, 1e-8}, Claim{"lshade", {}, 20000, 1e-8});
    const AnyProblem problem = HalfInfeasibleSphere(10);
    const AnyOptimizer optimizer = make_algorithm(c.algorithm, c.parameters);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        INFO(c.algorithm << " seed " << seed);
        const RunResult r = run_checked(problem, optimizer, evaluations(c.budget), seed);
        CHECK(r.best_fitness <= c.tolerance);
    }
}

TEST_CASE("the optimizers that claim it escape an all-infeasible start",
          "[algorithms][convergence][infinite]") {
    // Like the paper's scenarios, where every random path crosses a threat: the initial
    // population is (mostly) entirely +inf and the feasible region is 0.4 % of the box. The PSO
    // family makes no such claim: its particles contract onto their initial personal bests
    // while those are all +inf (docs/algorithms.md); the contract for every algorithm is only
    // that such a run ends cleanly (test_infinite_costs.cpp).
    const Claim c = GENERATE(Claim{"qpso", {{"population", std::int64_t(20)}}, 20000, 1e-2},
                             Claim{"ga", {{"population", std::int64_t(100)}}, 20000, 1e-2},
                             Claim{"de", {{"population", std::int64_t(20)}}, 20000, 1e-2},
                             Claim{"abc", {{"population", std::int64_t(20)}}, 20000, 1e-2},
                             Claim{"cmaes", {}, 20000, 1e-2}, Claim{"lshade", {}, 20000, 1e-2});
    const AnyOptimizer optimizer = make_algorithm(c.algorithm, c.parameters);
    std::size_t infeasible_starts = 0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        INFO(c.algorithm << " seed " << seed);
        const RunResult r =
            run_checked(CornerProblem{0.25, 0.1}, optimizer, evaluations(c.budget), seed);
        infeasible_starts += std::isinf(r.trace.front().best_fitness);
        CHECK(r.best_fitness < c.tolerance);
    }
    INFO(c.algorithm);
    CHECK(infeasible_starts >= 3);  // the plateau is really what is being tested
}
