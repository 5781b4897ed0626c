#include "starling/core/encodings/cartesian.hpp"
#include "starling/core/solve.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace starling;

namespace {

// A sphere that counts its evaluations, so the tests can see what the Run really asked for.
struct CountingSphere {
    Bounds box = Bounds::uniform(4, -5, 5);
    std::shared_ptr<std::uint64_t> count = std::make_shared<std::uint64_t>(0);
    std::string name() const { return "counting-sphere"; }
    std::size_t dimension() const { return box.size(); }
    const Bounds& bounds() const { return box; }
    double evaluate(std::span<const double> x) const {
        ++*count;
        double s = 0;
        for (double v : x)
            s += (v - 1) * (v - 1);
        return s;
    }
};

// Random search in batches of `batch`; optionally steps outside the box to test the check.
struct RandomSearch {
    std::size_t batch = 10;
    bool escape = false;
    std::string name() const { return "random-search"; }
    void optimize(Run& run) const {
        Matrix G(Eigen::Index(run.dimension()), Eigen::Index(batch));
        std::vector<double> f(batch);
        auto fill = [&] {
            for (Eigen::Index j = 0; j < G.cols(); ++j)
                for (Eigen::Index d = 0; d < G.rows(); ++d)
                    G(d, j) = run.random().uniform(run.bounds().lower[d], run.bounds().upper[d]);
            if (escape) G(0, 0) = run.bounds().upper[0] + 1;
        };
        fill();
        run.evaluate(G, f);
        run.end_initialization();
        while (!run.should_stop()) {
            fill();
            run.evaluate(G, f);
            run.end_iteration();
        }
    }
};

struct StopAfter final : Observer {
    std::uint64_t iterations;
    explicit StopAfter(std::uint64_t n) : iterations(n) {}
    Verdict on_iteration(const Progress& p) override {
        return p.iteration >= iterations ? Verdict::stop : Verdict::proceed;
    }
};

AnyEncoding cartesian_for(const AnyProblem& p) {
    return encodings::Cartesian(EncodingContext{p.bounds(), std::nullopt});
}

}  // namespace

TEST_CASE("the evaluation budget is exact, even inside a batch", "[run][termination]") {
    CountingSphere sphere;
    const AnyProblem problem(sphere);
    const auto result =
        solve(problem, cartesian_for(problem), RandomSearch{7}, {.evaluations = 123}, 5);
    CHECK(result.evaluations == 123);
    CHECK(*sphere.count == 123 + 1);  // + the final terms() of the best solution
    CHECK(result.stop_reason == StopReason::evaluations);
    CHECK(std::isfinite(result.best_fitness));
}

TEST_CASE("iterations count generations after the initial population", "[run][termination]") {
    const AnyProblem problem(CountingSphere{});
    const auto result =
        solve(problem, cartesian_for(problem), RandomSearch{10}, {.iterations = 5}, 1);
    CHECK(result.iterations == 5);
    CHECK(result.evaluations == 60);
    REQUIRE(result.trace.size() == 6);
    CHECK(result.trace.front().iteration == 0);
    CHECK(result.trace.front().evaluations == 10);
    CHECK(result.trace.back().evaluations == 60);
    for (std::size_t i = 1; i < result.trace.size(); ++i)
        CHECK(result.trace[i].best_fitness <= result.trace[i - 1].best_fitness);
    CHECK(result.trace.back().best_fitness == result.best_fitness);
}

TEST_CASE("a target fitness ends the run once reached", "[run][termination]") {
    const AnyProblem problem(CountingSphere{});
    const auto result = solve(problem, cartesian_for(problem), RandomSearch{50},
                              {.evaluations = 1000000, .target = 20.0}, 3);
    CHECK(result.stop_reason == StopReason::target);
    CHECK(result.best_fitness <= 20.0);
    CHECK(result.evaluations < 1000000);
}

TEST_CASE("wall time ends the run", "[run][termination]") {
    const AnyProblem problem(CountingSphere{});
    const auto result =
        solve(problem, cartesian_for(problem), RandomSearch{10}, {.seconds = 0.05}, 3);
    CHECK(result.stop_reason == StopReason::seconds);
}

TEST_CASE("any observer may stop the run", "[run][observer]") {
    const AnyProblem problem(CountingSphere{});
    StopAfter stop(3);
    const auto result =
        solve(problem, cartesian_for(problem), RandomSearch{10}, {.iterations = 100}, 3, {&stop});
    CHECK(result.stop_reason == StopReason::observer);
    CHECK(result.iterations == 3);
}

TEST_CASE("the best solution is decoded and described", "[run]") {
    const AnyProblem problem(CountingSphere{});
    const auto result =
        solve(problem, cartesian_for(problem), RandomSearch{20}, {.iterations = 20}, 9);
    REQUIRE(result.best_decision.size() == 4);
    CHECK(problem.evaluate(as_span(result.best_decision)) == result.best_fitness);
    CHECK(result.solution["x"].size() == 4);
    CHECK(result.evaluation.feasible);
}

TEST_CASE("the same seed gives the same run, another seed another", "[run][seed]") {
    const AnyProblem problem(CountingSphere{});
    const auto enc = cartesian_for(problem);
    const auto a = solve(problem, enc, RandomSearch{10}, {.iterations = 10}, 77);
    const auto b = solve(problem, enc, RandomSearch{10}, {.iterations = 10}, 77);
    const auto c = solve(problem, enc, RandomSearch{10}, {.iterations = 10}, 78);
    CHECK(a.best_fitness == b.best_fitness);
    CHECK(a.best_genotype == b.best_genotype);
    CHECK(a.best_fitness != c.best_fitness);
}

TEST_CASE("bound checking catches an optimizer that leaves the box", "[run]") {
    const AnyProblem problem(CountingSphere{});
    CHECK_THROWS_WITH(solve(problem, cartesian_for(problem), RandomSearch{5, true},
                            {.iterations = 2}, 1, {}, {.check_bounds = true}),
                      Catch::Contains("outside"));
}

TEST_CASE("NaN fitness is read as infinity", "[run]") {
    struct NanProblem {
        Bounds box = Bounds::uniform(2, 0, 1);
        std::string name() const { return "nan"; }
        std::size_t dimension() const { return 2; }
        const Bounds& bounds() const { return box; }
        double evaluate(std::span<const double>) const {
            return std::numeric_limits<double>::quiet_NaN();
        }
    };
    const AnyProblem problem(NanProblem{});
    const auto result =
        solve(problem, cartesian_for(problem), RandomSearch{4}, {.iterations = 3}, 1);
    CHECK(result.best_fitness == std::numeric_limits<double>::infinity());
    CHECK_FALSE(result.evaluation.feasible);
}

TEST_CASE("a run needs a termination and matching dimensions", "[run]") {
    const AnyProblem problem(CountingSphere{});
    CHECK_THROWS_WITH(solve(problem, cartesian_for(problem), RandomSearch{}, {}, 1),
                      Catch::Contains("needs a termination"));
    const AnyEncoding wrong =
        encodings::Cartesian(EncodingContext{Bounds::uniform(3, 0, 1), std::nullopt});
    CHECK_THROWS_WITH(solve(problem, wrong, RandomSearch{}, {.iterations = 1}, 1),
                      Catch::Contains("decodes to 3 values"));
}
