#pragma once
// The Run contract as functions: each runs an optimizer on a small problem and returns the
// faults it found (empty when the optimizer keeps the contract), so a test can assert both that
// every registered optimizer keeps it and that a broken one is caught.
//
// The cases come from the registry, not from a list of names: every algorithm it holds (the
// built-in ones, the tests' throw-away one, and a plugin's when STARLING_PLUGIN_PATH names it),
// each with the settings its parameter specs call for (small_settings), and one variant per
// other value of each of its choice and boolean parameters, so the code paths those switch
// are run too.

#include "algorithm_testing.hpp"

#include <string>
#include <vector>

namespace starling::testing {

using Faults = std::vector<std::string>;

// An algorithm and the parameters it runs with in a contract test.
struct ContractCase {
    std::string algorithm;
    Overrides parameters;
    std::string label() const;  // "ga (crossover: blend)"
};

// Settings that keep a contract run fast, read from the parameter specs: an integer parameter
// named "population" (or "size", or ending in "_population") whose default is above `size` is
// set to `size` (or its minimum, if larger). A default of 0 means the algorithm sizes it from
// the dimension (cmaes, lshade): small already, it is left alone.
Overrides small_settings(const ComponentInfo& info, std::int64_t size);

// Every algorithm of the registry at its small settings, then one case per other value of each
// choice and boolean parameter (the run's own parameters, run_settings.hpp, are left to
// test_constraint_rules.cpp). A variant the algorithm refuses to build (spso-plus refuses a
// neighbourhood topology with several sub-swarms) is left out: refusing is its contract there.
std::vector<ContractCase> contract_cases(const Registry& registry = test_registry(),
                                         std::int64_t size = 30);
AnyOptimizer make_case(const ContractCase& c, const Registry& registry = test_registry());

// Never a genotype outside the box (Run::evaluate throws under check_bounds), even when the
// optimum lies outside it; and the best found near the box's corner nearest the optimum.
Faults check_stays_in_box(const AnyOptimizer& optimizer);
// Exactly the evaluation budget (or fewer, stop reason "optimizer"); the trace ends at it.
Faults check_budget_exact(const AnyOptimizer& optimizer);
// Exactly the iterations asked for, each traced once, evaluations rising, best not worsening.
Faults check_iterations_traced(const AnyOptimizer& optimizer);
// Stops (stop reason "target") once the target value is reached, before the budget.
Faults check_stops_at_target(const AnyOptimizer& optimizer);
// The same seed gives bit-identical runs (best, genotype, trace); another seed another run.
Faults check_deterministic(const AnyOptimizer& optimizer);
// Runs through `encoding` on a toy path: a finite, valid length well below a random path's.
Faults check_through_encoding(const AnyOptimizer& optimizer, const std::string& encoding);
// +inf everywhere: ends at the budget and at the iteration limit (or earlier, saying so: stop
// reason "optimizer"), with finite genotypes.
Faults check_infinite_everywhere(const AnyOptimizer& optimizer);
// A problem with no variables is solved within the budget or refused with "no coordinates".
Faults check_no_variables(const AnyOptimizer& optimizer);

// "fault 1; fault 2" for INFO().
std::string describe(const Faults& faults);

}  // namespace starling::testing
