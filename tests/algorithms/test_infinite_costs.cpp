// Infeasible solutions cost +inf (the path model's convention). An optimizer facing nothing but
// +inf must neither crash, nor hang, nor produce NaN genotypes.

#include "contract_checks.hpp"
#include "corner_problem.hpp"

#include <catch2/catch.hpp>

using namespace starling;
using namespace starling::testing;

TEST_CASE("an infinite-everywhere problem ends cleanly under every termination",
          "[algorithms][infinite]") {
    // Every contract case: cmaes with IPOP restarts among them must keep searching to the end.
    const ContractCase c = GENERATE(from_range(contract_cases(test_registry(), 20)));
    const Faults faults = check_infinite_everywhere(make_case(c));
    INFO(c.label() << ": " << describe(faults));
    CHECK(faults.empty());
}

TEST_CASE("the built-in optimizers keep searching an infinite-everywhere problem to the end",
          "[algorithms][infinite]") {
    // None of them gives up on a plateau of +inf (the contract would let one stop early, saying
    // so): cmaes grows its step until the samples cover the box, with or without IPOP restarts.
    Registry builtin;
    encodings::register_components(builtin);
    algorithms::register_components(builtin);
    const ContractCase c = GENERATE_COPY(from_range(contract_cases(builtin, 20)));
    INFO(c.label());
    const RunResult r = run_checked(InfiniteEverywhere(5), make_case(c, builtin), evaluations(5000),
                                    1, "cartesian", builtin);
    CHECK(r.stop_reason == StopReason::evaluations);
    CHECK(r.evaluations == 5000);
}

TEST_CASE("a feasible region found late is still exploited", "[algorithms][infinite]") {
    // Feasible only in a small corner box: most initial populations are entirely infeasible.
    const std::string name = GENERATE(from_range(registered_algorithms()));
    INFO(name);
    const Overrides small = small_settings(test_registry().algorithm(name).info, 20);
    const RunResult r =
        run_checked(CornerProblem{0.4, 0.2}, make_algorithm(name, small), evaluations(20000), 4);
    CHECK(r.best_fitness < 1e-2);
}

TEST_CASE("abc: a colony whose every source is infeasible still moves", "[algorithms][abc]") {
    // Feasible only where every coordinate is below 0.15 (0.05 % of the box): the 20 initial
    // sources are all infeasible for these seeds, and limit is too large for any scout. Sources
    // that kept their place on a tie would stay infeasible for ever.
    const AnyOptimizer abc =
        make_algorithm("abc", {{"population", std::int64_t(20)}, {"limit", std::int64_t(1000000)}});
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        INFO("seed " << seed);
        const RunResult r = run_checked(CornerProblem{0.15, 0.0}, abc, evaluations(20000), seed);
        REQUIRE_FALSE(r.trace.empty());
        CHECK(std::isinf(r.trace.front().best_fitness));  // nothing feasible at the start
        CHECK(r.best_fitness < 1e-2);
    }
}

TEST_CASE("a problem without variables is refused or solved, never a crash",
          "[algorithms][degenerate]") {
    const std::string name = GENERATE(from_range(registered_algorithms()));
    INFO(name);
    const Faults faults = check_no_variables(
        make_algorithm(name, small_settings(test_registry().algorithm(name).info, 10)));
    INFO(describe(faults));
    CHECK(faults.empty());
}
