// Each optimizer reaches a stated tolerance on a 10-dimensional sphere shifted off the box
// centre, within a stated evaluation budget, for every one of five seeds. Budgets and
// tolerances leave a margin of at least a hundredfold over the worst of 20 seeds we measured.

#include "algorithm_testing.hpp"

#include <catch2/catch.hpp>

using namespace starling;
using namespace starling::testing;

namespace {

struct Case {
    std::string algorithm;
    Overrides parameters;
    std::uint64_t budget;
    double tolerance;
};

}  // namespace

TEST_CASE("every optimizer converges on a shifted sphere, D = 10", "[algorithms][convergence]") {
    const Case c = GENERATE(Case{"pso", {{"population", std::int64_t(40)}}, 20000, 1e-2},
                            Case{"qpso", {{"population", std::int64_t(40)}}, 20000, 1e-6},
                            Case{"ga", {{"population", std::int64_t(60)}}, 20000, 1e-2},
                            Case{"de", {{"population", std::int64_t(40)}}, 20000, 1e-10},
                            Case{"abc", {{"population", std::int64_t(20)}}, 20000, 1e-10},
                            Case{"cmaes", {}, 20000, 1e-10}, Case{"lshade", {}, 20000, 1e-10});
    const AnyProblem problem = ShiftedSphere(10);
    const AnyOptimizer optimizer = make_algorithm(c.algorithm, c.parameters);
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        INFO(c.algorithm << " seed " << seed);
        const RunResult r = run_checked(problem, optimizer, evaluations(c.budget), seed);
        CHECK(r.best_fitness <= c.tolerance);
        CHECK(r.evaluations <= c.budget);
    }
}

TEST_CASE("every optimizer finds the feasible optimum of a half-infeasible sphere",
          "[algorithms][convergence][infinite]") {
    // x_0 < 0 costs +inf: about half of every random population is infeasible.
    const Case c = GENERATE(Case{"pso", {{"population", std::int64_t(40)}}, 20000, 1e-1},
                            Case{"qpso", {{"population", std::int64_t(40)}}, 20000, 1e-4},
                            Case{"ga", {{"population", std::int64_t(60)}}, 20000, 1e-1},
                            Case{"de", {{"population", std::int64_t(40)}}, 20000, 1e-8},
                            Case{"abc", {{"population", std::int64_t(20)}}, 20000, 1e-8},
                            Case{"cmaes", {}, 20000, 1e-8}, Case{"lshade", {}, 20000, 1e-8});
    const AnyProblem problem = HalfInfeasibleSphere(10);
    const AnyOptimizer optimizer = make_algorithm(c.algorithm, c.parameters);
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        INFO(c.algorithm << " seed " << seed);
        const RunResult r = run_checked(problem, optimizer, evaluations(c.budget), seed);
        CHECK(r.best_fitness <= c.tolerance);
    }
}
