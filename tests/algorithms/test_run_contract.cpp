// What every optimizer owes the Run: it stays inside the genotype box, spends exactly the
// evaluation budget, counts iterations as the termination says, works through every encoding,
// and is a pure function of its seed.

#include "algorithm_testing.hpp"

#include <catch2/catch.hpp>

using namespace starling;
using namespace starling::testing;

namespace {

// Small populations keep these runs fast; the defaults are tested in test_registration.cpp.
struct Named {
    std::string algorithm;
    Overrides parameters;
};

// Every registered algorithm with a small population, and the variants whose code paths differ.
std::vector<Named> contract_cases() {
    std::vector<Named> cases;
    for (const std::string& name : registered_algorithms())
        cases.push_back({name, small_population(name, 30)});
    cases.push_back(
        {"pso", {{"population", std::int64_t(30)}, {"update", std::string("synchronous")}}});
    cases.push_back({"ga", {{"population", std::int64_t(31)}, {"elites", std::int64_t(3)}}});
    cases.push_back({"ga",
                     {{"population", std::int64_t(30)},
                      {"crossover", std::string("blend")},
                      {"mutation", std::string("gaussian")}}});
    cases.push_back({"abc", {{"population", std::int64_t(15)}, {"limit", std::int64_t(5)}}});
    cases.push_back({"cmaes", {{"restarts", std::string("ipop")}}});
    return cases;
}

Named any_algorithm() {
    return GENERATE(from_range(contract_cases()));
}

}  // namespace

TEST_CASE("optimizers never evaluate outside the box, even with the optimum outside it",
          "[algorithms][bounds]") {
    const Named a = any_algorithm();
    // The sphere's centre is outside [-5, 5]^6: the best points lie on the box's faces.
    const AnyProblem problem = ShiftedSphere(6, Vector::Constant(6, 9.0));
    INFO(a.algorithm);
    // check_bounds makes Run::evaluate throw at the first genotype outside the box.
    const RunResult r =
        run_checked(problem, make_algorithm(a.algorithm, a.parameters), evaluations(6000), 3);
    CHECK(r.best_genotype.maxCoeff() <= 5.0);
    CHECK(r.best_genotype.minCoeff() >= -5.0);
    CHECK(r.best_fitness < 6 * 4.0 * 4.0 + 1.0);  // near the corner (5, ..., 5): 6 x 16
}

TEST_CASE("optimizers stop at exactly the evaluation budget", "[algorithms][termination]") {
    const Named a = any_algorithm();
    const AnyProblem problem = ShiftedSphere(10);
    INFO(a.algorithm);
    // 1234 is no multiple of any population used here.
    const RunResult r =
        run_checked(problem, make_algorithm(a.algorithm, a.parameters), evaluations(1234), 11);
    if (r.stop_reason == StopReason::optimizer) {
        // A converged CMA-ES without restarts may end early, never late.
        CHECK(r.evaluations <= 1234);
    } else {
        CHECK(r.stop_reason == StopReason::evaluations);
        CHECK(r.evaluations == 1234);
    }
    REQUIRE_FALSE(r.trace.empty());
    CHECK(r.trace.back().evaluations == r.evaluations);
    CHECK(r.trace.front().iteration == 0);
}

TEST_CASE("optimizers run exactly the iterations asked for and trace each one",
          "[algorithms][termination]") {
    const Named a = any_algorithm();
    const AnyProblem problem = ShiftedSphere(10);
    INFO(a.algorithm);
    const RunResult r =
        run_checked(problem, make_algorithm(a.algorithm, a.parameters), iterations(25), 5);
    if (r.stop_reason != StopReason::optimizer) {
        CHECK(r.stop_reason == StopReason::iterations);
        CHECK(r.iterations == 25);
    }
    REQUIRE(r.trace.size() == r.iterations + 1);  // iteration 0 is the initial population
    for (std::size_t k = 0; k < r.trace.size(); ++k) {
        CHECK(r.trace[k].iteration == k);
        if (k > 0) {
            CHECK(r.trace[k].evaluations > r.trace[k - 1].evaluations);
            CHECK(r.trace[k].best_fitness <= r.trace[k - 1].best_fitness);
        }
    }
}

TEST_CASE("optimizers stop once the target is reached", "[algorithms][termination]") {
    const Named a = any_algorithm();
    const AnyProblem problem = ShiftedSphere(4);
    INFO(a.algorithm);
    Termination t{20000, {}, 1.0, {}};
    const RunResult r = run_checked(problem, make_algorithm(a.algorithm, a.parameters), t, 2);
    CHECK(r.stop_reason == StopReason::target);
    CHECK(r.best_fitness <= 1.0);
    CHECK(r.evaluations < 20000);
}

TEST_CASE("same seed, same run, another seed, another run", "[algorithms][reproducibility]") {
    const Named a = any_algorithm();
    const AnyProblem problem = ShiftedSphere(10);
    const AnyOptimizer optimizer = make_algorithm(a.algorithm, a.parameters);
    INFO(a.algorithm);
    const RunResult first = run_checked(problem, optimizer, evaluations(2000), 42);
    const RunResult again = run_checked(problem, optimizer, evaluations(2000), 42);
    const RunResult other = run_checked(problem, optimizer, evaluations(2000), 43);
    CHECK(first.best_fitness == again.best_fitness);  // bit-identical, not approximately
    CHECK(first.best_genotype == again.best_genotype);
    REQUIRE(first.trace.size() == again.trace.size());
    for (std::size_t k = 0; k < first.trace.size(); ++k) {
        CHECK(first.trace[k].evaluations == again.trace[k].evaluations);
        CHECK(first.trace[k].best_fitness == again.trace[k].best_fitness);
    }
    CHECK(first.best_genotype != other.best_genotype);
}

TEST_CASE("optimizers work through every encoding", "[algorithms][encodings]") {
    const Named a = any_algorithm();
    const std::string encoding = GENERATE(as<std::string>{}, "cartesian", "phase-angle",
                                          "spherical-chain", "hyperspherical");
    INFO(a.algorithm << " x " << encoding);
    const ToyPath path;
    const AnyProblem problem = path;
    const RunResult r = run_checked(problem, make_algorithm(a.algorithm, a.parameters),
                                    evaluations(3000), 8, encoding);
    CHECK(std::isfinite(r.best_fitness));
    CHECK(r.best_fitness >= path.straight_length() - 1e-9);
    // A random path through four random waypoints is about twice as long as the straight one;
    // every optimizer does much better than that in 3000 evaluations.
    CHECK(r.best_fitness < 1.5 * path.straight_length());
    if (r.stop_reason != StopReason::optimizer) CHECK(r.evaluations == 3000);
}
