// Schedules that depend on the run's length (QPSO's beta, L-SHADE's population size), CMA-ES
// restarts and ABC's scouts, observed through the run's own counters and trace.

#include "algorithm_testing.hpp"

#include "detail/run_length.hpp"

#include <catch2/catch.hpp>

using namespace starling;
using namespace starling::testing;

namespace {

std::vector<std::uint64_t> evaluations_per_iteration(const RunResult& r) {
    std::vector<std::uint64_t> steps;
    for (std::size_t k = 1; k < r.trace.size(); ++k)
        steps.push_back(r.trace[k].evaluations - r.trace[k - 1].evaluations);
    return steps;
}

void spend(Run& run, std::size_t n) {
    Matrix G = Matrix::Zero(Eigen::Index(run.dimension()), Eigen::Index(n));
    std::vector<double> f(n);
    run.evaluate(G, f);
}

}  // namespace

TEST_CASE("run length: the share of the run used, from the termination", "[algorithms][schedule]") {
    const AnyProblem problem = ShiftedSphere(2);
    const AnyEncoding encoding = make_encoding(test_registry(), "cartesian", problem);
    using algorithms::detail::RunLength;

    SECTION("evaluation budget, counted after the initial population") {
        Run run(problem, encoding, evaluations(110), 1);
        spend(run, 10);
        run.end_initialization();
        const RunLength length(run, 999);
        CHECK(length.fraction(run) == 0.0);
        spend(run, 50);
        CHECK(length.fraction(run) == Approx(0.5));
        spend(run, 50);
        CHECK(length.fraction(run) == 1.0);
    }
    SECTION("iteration limit") {
        Run run(problem, encoding, iterations(4), 1);
        spend(run, 10);
        run.end_initialization();
        const RunLength length(run, 999);
        run.end_iteration();
        CHECK(length.fraction(run) == Approx(0.25));
        run.end_iteration();
        CHECK(length.fraction(run) == Approx(0.5));
    }
    SECTION("both: whichever is nearer its end") {
        Run run(problem, encoding, Termination{1010, 10, {}, {}}, 1);
        spend(run, 10);
        run.end_initialization();
        const RunLength length(run, 999);
        spend(run, 100);
        run.end_iteration();
        run.end_iteration();
        CHECK(length.fraction(run) == Approx(0.2));  // 2 of 10 iterations beats 100 of 1000
    }
    SECTION("only a target: the fallback budget, then the final value") {
        Run run(problem, encoding, Termination{{}, {}, -1.0, {}}, 1);
        spend(run, 10);
        run.end_initialization();
        const RunLength length(run, 200);
        spend(run, 50);
        CHECK(length.fraction(run) == Approx(0.25));
        spend(run, 500);
        CHECK(length.fraction(run) == 1.0);
    }
}

TEST_CASE("lshade: the population shrinks linearly to min_population", "[algorithms][lshade]") {
    const AnyProblem problem = ShiftedSphere(10);
    const AnyOptimizer lshade = make_algorithm("lshade");

    SECTION("driven by the evaluation budget") {
        const RunResult r = run_checked(problem, lshade, evaluations(20000), 3);
        const auto steps = evaluations_per_iteration(r);
        REQUIRE(steps.size() > 10);
        CHECK(r.trace.front().evaluations == 180);  // 18 x D
        CHECK(steps.front() == 180);
        for (std::size_t k = 1; k + 1 < steps.size(); ++k)
            CHECK(steps[k] <= steps[k - 1]);
        CHECK(steps[steps.size() - 2] <= 8);  // the last full generation is almost down to 4
        CHECK(r.evaluations == 20000);
    }
    SECTION("driven by an iteration limit when there is no budget") {
        const RunResult r = run_checked(problem, lshade, iterations(50), 3);
        const auto steps = evaluations_per_iteration(r);
        REQUIRE(steps.size() == 50);
        CHECK(steps.front() == 180);
        // Before generation g (g - 1 done) the size is round(180 - 176 (g - 1) / 50).
        CHECK(steps[25] == 180 - 176 * 25 / 50);
        CHECK(steps.back() == 8);  // round(180 - 176 x 49 / 50) = round(7.52)
    }
}

TEST_CASE("cmaes: stops when converged, or restarts with a doubled population (IPOP)",
          "[algorithms][cmaes]") {
    const AnyProblem problem = ShiftedSphere(10);
    const RunResult plain = run_checked(problem, make_algorithm("cmaes"), evaluations(50000), 7);
    CHECK(plain.stop_reason == StopReason::optimizer);
    CHECK(plain.evaluations < 50000);
    CHECK(plain.best_fitness < 1e-10);
    for (auto step : evaluations_per_iteration(plain))
        CHECK(step == 10);  // 4 + floor(3 ln 10)

    const RunResult ipop =
        run_checked(problem, make_algorithm("cmaes", {{"restarts", std::string("ipop")}}),
                    evaluations(50000), 7);
    CHECK(ipop.evaluations == 50000);
    const auto steps = evaluations_per_iteration(ipop);
    CHECK(std::count(steps.begin(), steps.end(), 20u) > 0);
    CHECK(std::count(steps.begin(), steps.end(), 40u) > 0);

    const RunResult capped = run_checked(
        problem,
        make_algorithm("cmaes",
                       {{"restarts", std::string("ipop")}, {"max_restarts", std::int64_t(1)}}),
        evaluations(50000), 7);
    CHECK(capped.stop_reason == StopReason::optimizer);
    const auto capped_steps = evaluations_per_iteration(capped);
    CHECK(std::count(capped_steps.begin(), capped_steps.end(), 40u) == 0);
}

TEST_CASE("abc: a cycle costs two evaluations per source, plus one per scout",
          "[algorithms][abc]") {
    const AnyProblem problem = ShiftedSphere(5);
    const auto scouts = [&](std::int64_t limit) {
        const RunResult r = run_checked(
            problem, make_algorithm("abc", {{"population", std::int64_t(10)}, {"limit", limit}}),
            iterations(100), 2);
        std::size_t count = 0;
        for (auto step : evaluations_per_iteration(r)) {
            CHECK((step == 20 || step == 21));
            count += step == 21;
        }
        return count;
    };
    CHECK(scouts(1000000) == 0);
    CHECK(scouts(3) > 10);
}

TEST_CASE("population-based optimizers spend one population per iteration",
          "[algorithms][termination]") {
    const AnyProblem problem = ShiftedSphere(5);
    const auto steps_of = [&](const std::string& name, const Overrides& p) {
        return evaluations_per_iteration(
            run_checked(problem, make_algorithm(name, p), iterations(10), 1));
    };
    for (auto s : steps_of("pso", {{"population", std::int64_t(17)}}))
        CHECK(s == 17);
    for (auto s : steps_of("qpso", {{"population", std::int64_t(17)}}))
        CHECK(s == 17);
    for (auto s : steps_of("de", {{"population", std::int64_t(17)}}))
        CHECK(s == 17);
    // GA: the elites are not evaluated again.
    for (auto s : steps_of("ga", {{"population", std::int64_t(17)}, {"elites", std::int64_t(3)}}))
        CHECK(s == 14);
}
