// The GA's extension point: problem-specific operators looked up by name in the registry.

#include "algorithm_testing.hpp"

#include <catch2/catch.hpp>

#include <atomic>

using namespace starling;
using namespace starling::testing;

namespace {

// Sets one random coordinate to its lower bound and counts how often it was applied.
class LowerOneCoordinate final : public VariationOperator {
  public:
    explicit LowerOneCoordinate(std::shared_ptr<std::atomic<long>> calls)
        : calls_(std::move(calls)) {}
    std::string name() const override { return "test-lower-one"; }
    void apply(std::span<double> genotype, const VariationContext& context,
               Random& random) const override {
        ++*calls_;
        const auto d = std::size_t(random.below(genotype.size()));
        genotype[d] = context.genotype_bounds.lower[Eigen::Index(d)];
    }

  private:
    std::shared_ptr<std::atomic<long>> calls_;
};

// Deliberately breaks the operator contract: the GA must still not evaluate outside the box.
class Overshoot final : public VariationOperator {
  public:
    std::string name() const override { return "test-overshoot"; }
    void apply(std::span<double> genotype, const VariationContext& context,
               Random&) const override {
        genotype[0] = context.genotype_bounds.upper[0] + 1.0;
    }
};

Registry registry_with_operators(const std::shared_ptr<std::atomic<long>>& calls) {
    Registry registry = make_test_registry();
    registry.add(OperatorEntry{{"test-lower-one", "sets a coordinate to its lower bound", {}},
                               [calls](const ParameterSet&) {
                                   return std::make_shared<const LowerOneCoordinate>(calls);
                               }});
    registry.add(
        OperatorEntry{{"test-overshoot", "leaves the box (a broken operator)", {}},
                      [](const ParameterSet&) { return std::make_shared<const Overshoot>(); }});
    return registry;
}

}  // namespace

TEST_CASE("ga: an unknown operator is a clear error listing the known ones", "[algorithms][ga]") {
    const auto calls = std::make_shared<std::atomic<long>>(0);
    const Registry registry = registry_with_operators(calls);
    try {
        make_algorithm("ga", {{"operators", std::string("test-lower-one, no-such-operator")}},
                       registry);
        FAIL("an unknown operator was accepted");
    } catch (const Error& e) {
        const std::string message = e.what();
        CHECK_THAT(message, Catch::Contains("operators"));
        CHECK_THAT(message, Catch::Contains("'no-such-operator'"));
        CHECK_THAT(message, Catch::Contains("test-lower-one"));
        CHECK_THAT(message, Catch::Contains("test-overshoot"));
    }
    // With no operator registered at all (no plugin loaded either) the message says so.
    Registry builtin;
    algorithms::register_components(builtin);
    CHECK_THROWS_WITH(make_algorithm("ga", {{"operators", std::string("path-add-node")}}, builtin),
                      Catch::Contains("'path-add-node'") && Catch::Contains("(none)"));
}

TEST_CASE("ga: named operators are applied to children at operator_rate", "[algorithms][ga]") {
    const auto calls = std::make_shared<std::atomic<long>>(0);
    const Registry registry = registry_with_operators(calls);
    const AnyProblem problem = ShiftedSphere(6);
    const Overrides base{{"population", std::int64_t(20)},
                         {"elites", std::int64_t(2)},
                         {"operators", std::string(" test-lower-one ,")}};

    Overrides never = base;
    never["operator_rate"] = 0.0;
    run_checked(problem, make_algorithm("ga", never, registry), iterations(10), 1, "cartesian",
                registry);
    CHECK(calls->load() == 0);

    Overrides always = base;
    always["operator_rate"] = 1.0;
    run_checked(problem, make_algorithm("ga", always, registry), iterations(10), 1, "cartesian",
                registry);
    // 10 generations x 18 children, produced in pairs (nine pairs, none discarded).
    CHECK(calls->load() == 10 * 18);
}

TEST_CASE("ga: children stay in the box even if an operator breaks its promise",
          "[algorithms][ga][bounds]") {
    const auto calls = std::make_shared<std::atomic<long>>(0);
    const Registry registry = registry_with_operators(calls);
    const Overrides p{{"population", std::int64_t(20)},
                      {"operators", std::string("test-overshoot")},
                      {"operator_rate", 1.0}};
    CHECK_NOTHROW(run_checked(ShiftedSphere(4), make_algorithm("ga", p, registry), iterations(5), 1,
                              "cartesian", registry));
}
