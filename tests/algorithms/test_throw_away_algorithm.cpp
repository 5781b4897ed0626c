// Adding an algorithm needs no test list: the contract checks run over whatever the registry
// holds. Shown with the throw-away local search the test registry adds next to the built-ins
// (algorithm_testing.hpp), and with deliberately broken optimizers, registered the same way,
// whose faults the check functions must report.

#include "contract_checks.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>

using namespace starling;
using namespace starling::testing;

namespace {

// Evaluates uniform samples, generation after generation, through the Run.
void sample_generation(Run& run, Matrix& G, std::vector<Fitness>& f) {
    run.initialize(G);
    run.evaluate(G, f);
}

// Broken: evaluates its first generation, then returns without telling the run it stopped, so
// it spends less than the budget and says nothing.
struct StopsEarly {
    std::string name() const { return "stops-early"; }
    void optimize(Run& run) const {
        Matrix G(Eigen::Index(run.dimension()), 10);
        std::vector<Fitness> f(10, Run::worst());
        sample_generation(run, G, f);
        run.end_initialization();
    }
};

// Broken: its own random numbers, from a counter shared by every run, instead of the run's
// random source, so the same seed gives another run each time.
struct IgnoresTheSeed {
    std::string name() const { return "ignores-the-seed"; }
    void optimize(Run& run) const {
        static std::atomic<std::uint64_t> runs{0};
        Random own(1000 + runs++);
        const Bounds& box = run.bounds();
        Matrix G(Eigen::Index(run.dimension()), 10);
        std::vector<Fitness> f(10, Run::worst());
        bool first = true;
        while (first || !run.should_stop()) {
            for (Eigen::Index j = 0; j < G.cols(); ++j)
                for (Eigen::Index d = 0; d < G.rows(); ++d)
                    G(d, j) = own.uniform(box.lower[d], box.upper[d]);
            run.evaluate(G, f);
            if (first) {
                run.end_initialization();
                first = false;
            } else {
                run.end_iteration();
            }
        }
    }
};

// Broken: steps a sample past the upper bound before evaluating it.
struct LeavesTheBox {
    std::string name() const { return "leaves-the-box"; }
    void optimize(Run& run) const {
        Matrix G(Eigen::Index(run.dimension()), 10);
        std::vector<Fitness> f(10, Run::worst());
        sample_generation(run, G, f);
        run.end_initialization();
        while (!run.should_stop()) {
            run.initialize(G);
            G(0, 0) = run.bounds().upper[0] + 0.5;
            run.evaluate(G, f);
            run.end_iteration();
        }
    }
};

template <class O>
void add_broken(Registry& registry, const std::string& name) {
    registry.add(
        AlgorithmEntry{{name, "deliberately broken, for the tests", {}},
                       "cartesian",
                       "the tests",
                       [](const ParameterSet&, const Registry&) { return AnyOptimizer(O{}); }});
}

// The built-ins and the broken ones side by side, as a plugin's would be.
Registry registry_with_broken_algorithms() {
    Registry registry;
    encodings::register_components(registry);
    algorithms::register_components(registry);
    registry.set_origin("tests/algorithms (broken on purpose)");
    add_broken<StopsEarly>(registry, "stops-early");
    add_broken<IgnoresTheSeed>(registry, "ignores-the-seed");
    add_broken<LeavesTheBox>(registry, "leaves-the-box");
    return registry;
}

bool mentions(const Faults& faults, const std::string& words) {
    return std::any_of(faults.begin(), faults.end(), [&](const std::string& fault) {
        return fault.find(words) != std::string::npos;
    });
}

}  // namespace

TEST_CASE("a newly registered algorithm is among the contract cases without a list to edit",
          "[algorithms][contract]") {
    const std::vector<ContractCase> cases = contract_cases();
    CHECK(std::count_if(cases.begin(), cases.end(), [](const ContractCase& c) {
              return c.algorithm == "throw-away-local-search";
          }) == 1);  // no choice or boolean parameter of its own: no variants
    const Registry broken = registry_with_broken_algorithms();
    const std::vector<ContractCase> broken_cases = contract_cases(broken);
    for (const char* name : {"stops-early", "ignores-the-seed", "leaves-the-box"}) {
        INFO(name);
        CHECK(std::any_of(broken_cases.begin(), broken_cases.end(),
                          [&](const ContractCase& c) { return c.algorithm == name; }));
    }
}

TEST_CASE("a plugin's algorithm is among the contract cases when the plugin is loaded",
          "[algorithms][contract]") {
    // tests/algorithms/CMakeLists.txt runs this binary a second time with the Grey Wolf example
    // loaded as a plugin and STARLING_CONTRACT_EXPECTS=gwo.
    const char* expected = std::getenv("STARLING_CONTRACT_EXPECTS");
    if (!expected || !*expected) return;
    const std::vector<ContractCase> cases = contract_cases();
    INFO("expected " << expected << " from a plugin on STARLING_PLUGIN_PATH");
    CHECK(std::any_of(cases.begin(), cases.end(),
                      [&](const ContractCase& c) { return c.algorithm == expected; }));
    REQUIRE(test_registry().find_algorithm(expected));
    CHECK(test_registry().algorithm(expected).origin != "built-in");
}

TEST_CASE("the throw-away algorithm keeps the whole contract", "[algorithms][contract]") {
    const AnyOptimizer throw_away = make_algorithm("throw-away-local-search");
    for (const Faults& faults :
         {check_stays_in_box(throw_away), check_budget_exact(throw_away),
          check_iterations_traced(throw_away), check_stops_at_target(throw_away),
          check_deterministic(throw_away), check_infinite_everywhere(throw_away),
          check_no_variables(throw_away), check_through_encoding(throw_away, "spherical-chain")}) {
        INFO(describe(faults));
        CHECK(faults.empty());
    }
}

TEST_CASE("the checks catch an optimizer that stops short of its budget",
          "[algorithms][contract]") {
    const Registry registry = registry_with_broken_algorithms();
    const AnyOptimizer broken = make_algorithm("stops-early", {}, registry);
    const Faults faults = check_budget_exact(broken);
    INFO(describe(faults));
    CHECK(mentions(faults, "10 evaluations of a budget of 1234"));
    CHECK(mentions(faults, "stop reason none"));
}

TEST_CASE("the checks catch an optimizer that ignores the run's seed", "[algorithms][contract]") {
    const Registry registry = registry_with_broken_algorithms();
    const AnyOptimizer broken = make_algorithm("ignores-the-seed", {}, registry);
    const Faults faults = check_deterministic(broken);
    INFO(describe(faults));
    CHECK(mentions(faults, "seed 42 twice"));
    // It keeps the rest of the contract: only the seed is at fault.
    CHECK(check_budget_exact(broken).empty());
}

TEST_CASE("the checks catch an optimizer that evaluates outside the box",
          "[algorithms][contract]") {
    const Registry registry = registry_with_broken_algorithms();
    const AnyOptimizer broken = make_algorithm("leaves-the-box", {}, registry);
    const Faults faults = check_stays_in_box(broken);
    INFO(describe(faults));
    REQUIRE(faults.size() == 1);
    CHECK(mentions(faults, "threw: optimizer asked for genotype[0] = 5.5 outside [-5, 5]"));
}
