// What every optimizer owes the Run: it stays inside the genotype box, spends exactly the
// evaluation budget, counts iterations as the termination says, stops at the target, works
// through every encoding, and is a pure function of its seed. The cases are whatever the
// registry holds (contract_checks.hpp): an algorithm added to it, built in or from a plugin, is
// checked here without editing this file.

#include "contract_checks.hpp"

#include <catch2/catch.hpp>

using namespace starling;
using namespace starling::testing;

namespace {

// Every registered algorithm at small settings and each of its choice and boolean variants,
// then code paths that only an integer setting reaches: elites that leave an odd number of
// children, and ABC scouts (a small limit). These add runs; they are not what makes an
// algorithm covered.
std::vector<ContractCase> all_cases() {
    std::vector<ContractCase> cases = contract_cases();
    cases.push_back({"ga", {{"population", std::int64_t(31)}, {"elites", std::int64_t(3)}}});
    cases.push_back({"abc", {{"population", std::int64_t(15)}, {"limit", std::int64_t(5)}}});
    return cases;
}

ContractCase any_case() {
    return GENERATE(from_range(all_cases()));
}

void require_no_faults(const ContractCase& c, const Faults& faults) {
    INFO(c.label() << ": " << describe(faults));
    CHECK(faults.empty());
}

}  // namespace

TEST_CASE("the contract cases cover every registered algorithm", "[algorithms][registry]") {
    const std::vector<ContractCase> cases = contract_cases();
    for (const auto& [name, entry] : test_registry().algorithms()) {
        INFO(name);
        CHECK(std::any_of(cases.begin(), cases.end(),
                          [&](const ContractCase& c) { return c.algorithm == name; }));
    }
    // The variants: each other value of a choice, e.g. pso's synchronous update.
    CHECK(std::any_of(cases.begin(), cases.end(), [](const ContractCase& c) {
        return c.algorithm == "pso" && c.parameters.count("update") &&
               std::get<std::string>(c.parameters.at("update")) == "synchronous";
    }));
}

TEST_CASE("optimizers never evaluate outside the box, even with the optimum outside it",
          "[algorithms][bounds]") {
    const ContractCase c = any_case();
    require_no_faults(c, check_stays_in_box(make_case(c)));
}

TEST_CASE("optimizers stop at exactly the evaluation budget", "[algorithms][termination]") {
    const ContractCase c = any_case();
    require_no_faults(c, check_budget_exact(make_case(c)));
}

TEST_CASE("optimizers run exactly the iterations asked for and trace each one",
          "[algorithms][termination]") {
    const ContractCase c = any_case();
    require_no_faults(c, check_iterations_traced(make_case(c)));
}

TEST_CASE("optimizers stop once the target is reached", "[algorithms][termination]") {
    const ContractCase c = any_case();
    require_no_faults(c, check_stops_at_target(make_case(c)));
}

TEST_CASE("same seed, same run, another seed, another run", "[algorithms][reproducibility]") {
    const ContractCase c = any_case();
    require_no_faults(c, check_deterministic(make_case(c)));
}

TEST_CASE("optimizers work through every encoding", "[algorithms][encodings]") {
    const ContractCase c = any_case();
    const AnyOptimizer optimizer = make_case(c);
    for (const auto& [encoding, entry] : test_registry().encodings()) {
        INFO("encoding " << encoding);
        require_no_faults(c, check_through_encoding(optimizer, encoding));
    }
}
