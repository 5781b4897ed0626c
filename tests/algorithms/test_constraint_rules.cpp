// Every constraint rule in every optimizer the registry holds: started where nothing is
// feasible, a run guided by the violation (deb, penalty) must reach a small feasible region, and
// the death penalty must reach a larger one it can only find by search. An algorithm added to
// the registry is covered without editing this file.

#include "contract_checks.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace starling;
using namespace starling::testing;

namespace {

// Minimise the sum of the coordinates in [0, 1]^4, subject to lying within `radius` of
// (0.8, 0.8, 0.8, 0.8). The unconstrained optimum (the origin) is far from the feasible ball, so
// an optimizer that ignored the violation would end infeasible.
struct Ball {
    double radius = 0.05;
    Bounds box = Bounds::uniform(4, 0.0, 1.0);
    std::string name() const { return "ball"; }
    std::size_t dimension() const { return 4; }
    const Bounds& bounds() const { return box; }
    double distance(std::span<const double> x) const {
        double s = 0.0;
        for (double v : x)
            s += (v - 0.8) * (v - 0.8);
        return std::sqrt(s);
    }
    ConstrainedCost evaluate_constrained(std::span<const double> x) const {
        double cost = 0.0;
        for (double v : x)
            cost += v;
        return {cost, std::max(0.0, distance(x) - radius)};
    }
    double evaluate(std::span<const double> x) const {
        const ConstrainedCost c = evaluate_constrained(x);
        return c.violation > 0.0 ? std::numeric_limits<double>::infinity() : c.cost;
    }
};

RunResult run_with_rule(const std::string& algorithm, const std::string& rule, double radius,
                        std::uint64_t seed) {
    Overrides parameters = small_settings(test_registry().algorithm(algorithm).info, 20);
    parameters["constraints"] = rule;
    parameters["initialization"] = std::string("uniform");
    const AlgorithmEntry& entry = test_registry().algorithm(algorithm);
    const ParameterSet p =
        resolve_parameters(entry.info, parameters, ConfigLocation{"test", algorithm});
    const AnyProblem problem = Ball{radius};
    const AnyEncoding encoding = make_encoding(test_registry(), "cartesian", problem);
    RunOptions options{.check_bounds = true};
    options.settings = run_settings(p);
    return solve(problem, encoding, entry.make(p, test_registry()), evaluations(20000), seed, {},
                 options);
}

}  // namespace

TEST_CASE("the test problem starts every run infeasible", "[algorithms][constraints]") {
    // 20 uniform points in [0, 1]^4 all miss a ball of radius 0.05 (3e-5 of the box) with
    // overwhelming odds; check it for the seed used below.
    Random rng(7);
    const Ball ball;
    std::vector<double> x(4);
    for (int i = 0; i < 200; ++i) {
        for (double& v : x)
            v = rng.uniform();
        CHECK(ball.evaluate_constrained(x).violation > 0.0);
    }
}

TEST_CASE(
    "deb and penalty lead every optimizer from an all-infeasible start to the feasible "
    "region",
    "[algorithms][constraints]") {
    const std::vector<std::string> names = registered_algorithms();
    REQUIRE(names.size() >= 11);  // the ten built-in names and the tests' throw-away one
    for (const std::string& name : names) {
        for (const std::string rule : {"deb", "penalty"}) {
            INFO(name << " under constraints: " << rule);
            const RunResult r = run_with_rule(name, rule, 0.05, 7);
            CHECK(r.evaluation.feasible);
            CHECK(r.evaluation.violation == 0.0);
            CHECK(std::isfinite(r.best_fitness));
            // The constrained optimum lies on the ball's near side: sum = 3.2 - 2 * 0.05.
            CHECK(r.best_fitness < 3.2);
        }
    }
}

TEST_CASE("the death penalty finds a feasible region by search alone",
          "[algorithms][constraints]") {
    // A ball of radius 0.3 is 4 % of the box: found by sampling, then exploited.
    for (const std::string& name : registered_algorithms()) {
        INFO(name << " under constraints: death");
        const RunResult r = run_with_rule(name, "death", 0.3, 7);
        CHECK(r.evaluation.feasible);
        CHECK(r.best_fitness < 3.2);
    }
}

TEST_CASE("an infeasible best reports its violation", "[algorithms][constraints]") {
    // Too few evaluations to reach the ball: under deb the best is the least violating solution
    // seen, reported with +inf fitness and its violation; under death nothing ranks it.
    Overrides p = small_settings(test_registry().algorithm("pso").info, 20);
    p["constraints"] = std::string("deb");
    const AlgorithmEntry& entry = test_registry().algorithm("pso");
    const ParameterSet parameters =
        resolve_parameters(entry.info, p, ConfigLocation{"test", "pso"});
    const AnyProblem problem = Ball{0.05};
    const AnyEncoding encoding = make_encoding(test_registry(), "cartesian", problem);
    RunOptions options;
    options.settings = run_settings(parameters);
    const RunResult early = solve(problem, encoding, entry.make(parameters, test_registry()),
                                  evaluations(20), 3, {}, options);
    CHECK_FALSE(early.evaluation.feasible);
    CHECK(std::isinf(early.best_fitness));
    CHECK(early.evaluation.violation > 0.0);
    CHECK(std::isfinite(early.evaluation.violation));
    // The best is the least violating of the 20 evaluated: the trace says how far it was.
    REQUIRE_FALSE(early.trace.empty());
    CHECK(early.trace.back().best_violation == Approx(early.evaluation.violation));
}
