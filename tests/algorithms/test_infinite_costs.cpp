// Infeasible solutions cost +inf (the path model's convention). An optimizer facing nothing but
// +inf must neither crash, nor hang, nor produce NaN genotypes.

#include "algorithm_testing.hpp"

#include <catch2/catch.hpp>

using namespace starling;
using namespace starling::testing;

TEST_CASE("an infinite-everywhere problem ends cleanly under every termination",
          "[algorithms][infinite]") {
    const std::string name =
        GENERATE(as<std::string>{}, "pso", "qpso", "ga", "de", "abc", "cmaes", "lshade");
    const Overrides small = name == "cmaes" || name == "lshade"
                                ? Overrides{}
                                : Overrides{{"population", std::int64_t(20)}};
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
    const std::string name =
        GENERATE(as<std::string>{}, "pso", "qpso", "ga", "de", "abc", "cmaes", "lshade");
    const Overrides small = name == "cmaes" || name == "lshade"
                                ? Overrides{}
                                : Overrides{{"population", std::int64_t(20)}};
    INFO(name);
    const RunResult r = run_checked(Corner{}, make_algorithm(name, small), evaluations(20000), 4);
    CHECK(r.best_fitness < 1e-2);
}
