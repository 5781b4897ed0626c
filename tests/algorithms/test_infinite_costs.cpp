// Infeasible solutions cost +inf (the path model's convention). An optimizer facing nothing but
// +inf must neither crash, nor hang, nor produce NaN genotypes.

#include "algorithm_testing.hpp"

#include <catch2/catch.hpp>

using namespace starling;
using namespace starling::testing;

namespace {
struct Named {
    std::string algorithm;
    Overrides parameters;
};
}  // namespace

TEST_CASE("an infinite-everywhere problem ends cleanly under every termination",
          "[algorithms][infinite]") {
    const std::string name = GENERATE(from_range(registered_algorithms()));
    const Overrides small = small_population(name, 20);
    const AnyOptimizer optimizer = make_algorithm(name, small);
    const AnyProblem problem = InfiniteEverywhere(5);
    INFO(name);

    SECTION("evaluation budget") {
        const RunResult r = run_checked(problem, optimizer, evaluations(2345), 1);
        CHECK(r.evaluations == 2345);
        CHECK(r.stop_reason == StopReason::evaluations);
        CHECK(std::isinf(r.best_fitness));
        CHECK(r.best_genotype.allFinite());
    }
    SECTION("iteration limit") {
        const RunResult r = run_checked(problem, optimizer, iterations(60), 1);
        CHECK(r.iterations == 60);
        CHECK(r.best_genotype.allFinite());
    }
    SECTION("cmaes with IPOP restarts keeps searching") {
        if (name != "cmaes") return;
        const RunResult r =
            run_checked(problem, make_algorithm("cmaes", {{"restarts", std::string("ipop")}}),
                        evaluations(5000), 1);
        CHECK(r.evaluations == 5000);
    }
}

TEST_CASE("a feasible region found late is still exploited", "[algorithms][infinite]") {
    // Feasible only in a small corner box: most initial populations are entirely infeasible.
    struct Corner {
        Bounds box = Bounds::uniform(4, 0.0, 1.0);
        std::string name() const { return "corner"; }
        std::size_t dimension() const { return 4; }
        const Bounds& bounds() const { return box; }
        double evaluate(std::span<const double> x) const {
            double s = 0.0;
            for (double v : x) {
                if (v > 0.4) return std::numeric_limits<double>::infinity();
                s += (v - 0.2) * (v - 0.2);
            }
            return s;
        }
    };
    const std::string name = GENERATE(from_range(registered_algorithms()));
    const Overrides small = small_population(name, 20);
    INFO(name);
    const RunResult r = run_checked(Corner{}, make_algorithm(name, small), evaluations(20000), 4);
    CHECK(r.best_fitness < 1e-2);
}

TEST_CASE("abc: a colony whose every source is infeasible still moves", "[algorithms][abc]") {
    // Feasible only where every coordinate is below 0.15 (0.05 % of the box): the 20 initial
    // sources are all infeasible for these seeds, and limit is too large for any scout. Sources
    // that kept their place on a tie would stay infeasible for ever.
    struct SmallCorner {
        Bounds box = Bounds::uniform(4, 0.0, 1.0);
        std::string name() const { return "small-corner"; }
        std::size_t dimension() const { return 4; }
        const Bounds& bounds() const { return box; }
        double evaluate(std::span<const double> x) const {
            double s = 0.0;
            for (double v : x) {
                if (v > 0.15) return std::numeric_limits<double>::infinity();
                s += v * v;
            }
            return s;
        }
    };
    const AnyOptimizer abc =
        make_algorithm("abc", {{"population", std::int64_t(20)}, {"limit", std::int64_t(1000000)}});
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        INFO("seed " << seed);
        const RunResult r = run_checked(SmallCorner{}, abc, evaluations(20000), seed);
        REQUIRE_FALSE(r.trace.empty());
        CHECK(std::isinf(r.trace.front().best_fitness));  // nothing feasible at the start
        CHECK(r.best_fitness < 1e-2);
    }
}

TEST_CASE("every optimizer escapes an all-infeasible start", "[algorithms][infinite]") {
    // Like the paper's scenarios, where every random path crosses a threat: the initial
    // population is (mostly) entirely +inf and the feasible region is 0.4 % of the box.
    // pso is left out: its particles contract onto their initial personal bests while those are
    // all +inf (see docs/algorithms.md).
    struct SmallCorner {
        Bounds box = Bounds::uniform(4, 0.0, 1.0);
        std::string name() const { return "small-corner"; }
        std::size_t dimension() const { return 4; }
        const Bounds& bounds() const { return box; }
        double evaluate(std::span<const double> x) const {
            double s = 0.0;
            for (double v : x) {
                if (v > 0.25) return std::numeric_limits<double>::infinity();
                s += (v - 0.1) * (v - 0.1);
            }
            return s;
        }
    };
    const Named a = GENERATE(Named{"qpso", {{"population", std::int64_t(20)}}},
                             Named{"ga", {{"population", std::int64_t(100)}}},
                             Named{"de", {{"population", std::int64_t(20)}}},
                             Named{"abc", {{"population", std::int64_t(20)}}}, Named{"cmaes", {}},
                             Named{"lshade", {}});
    const AnyOptimizer optimizer = make_algorithm(a.algorithm, a.parameters);
    std::size_t infeasible_starts = 0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        INFO(a.algorithm << " seed " << seed);
        const RunResult r = run_checked(SmallCorner{}, optimizer, evaluations(20000), seed);
        infeasible_starts += std::isinf(r.trace.front().best_fitness);
        CHECK(r.best_fitness < 1e-2);
    }
    INFO(a.algorithm);
    CHECK(infeasible_starts >= 3);  // the plateau is really what is being tested
}

TEST_CASE("a problem without variables is refused or solved, never a crash",
          "[algorithms][degenerate]") {
    struct Empty {
        Bounds box = Bounds::uniform(0, 0.0, 1.0);
        std::string name() const { return "empty"; }
        std::size_t dimension() const { return 0; }
        const Bounds& bounds() const { return box; }
        double evaluate(std::span<const double>) const { return 1.0; }
    };
    const std::string name = GENERATE(from_range(registered_algorithms()));
    INFO(name);
    const Overrides small = small_population(name, 10);
    try {
        const RunResult r = run_checked(Empty{}, make_algorithm(name, small), evaluations(50), 1);
        CHECK(r.evaluations <= 50);
    } catch (const Error& e) {
        CHECK_THAT(std::string(e.what()), Catch::Contains("no coordinates"));
    }
}
