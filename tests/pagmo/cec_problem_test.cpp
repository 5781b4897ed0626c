// pagmo's CEC2013 and CEC2014 suites as starling problems.
#include "starling/pagmo/cec_problem.hpp"

#include "starling/algorithms/register.hpp"

#include "bridge_fixture.hpp"

#include <catch2/catch.hpp>

#include <fmt/format.h>

using namespace starling;
using namespace starling::testing;
using starling::pagmo_bridge::CecProblem;
using starling::pagmo_bridge::CecSuite;

namespace {

AnyProblem make_cec(const std::string& name, std::int64_t dimension) {
    const ProblemEntry& entry = bridge_registry().problem(name);
    return entry.make(resolve_parameters(entry.info, {{"dimension", dimension}}, {"test", name}),
                      ProblemContext{});
}

}  // namespace

TEST_CASE("both CEC suites are registered, one problem per function") {
    for (unsigned id = 1; id <= 30; ++id)
        CHECK(bridge_registry().find_problem(fmt::format("cec2014-f{}", id)) != nullptr);
    for (unsigned id = 1; id <= 28; ++id)
        CHECK(bridge_registry().find_problem(fmt::format("cec2013-f{}", id)) != nullptr);
    CHECK(bridge_registry().find_problem("cec2014-f31") == nullptr);
    CHECK(bridge_registry().find_problem("cec2013-f29") == nullptr);
}

TEST_CASE("a dimension pagmo has no data for is refused, naming the allowed ones") {
    try {
        make_cec("cec2014-f3", 7);
        FAIL("dimension 7 accepted");
    } catch (const ConfigError& e) {
        CHECK(e.where().key == "dimension");
        CHECK_THAT(e.what(), Catch::Contains("2, 10, 20, 30, 50, 100") && Catch::Contains("7"));
    }
    CHECK_THROWS_WITH(make_cec("cec2013-f1", 15), Catch::Contains("2, 5, 10, 20, 30, 40"));
    // Out of the parameter's range altogether: the parameter check says so first.
    CHECK_THROWS_AS(make_cec("cec2014-f1", 200), ConfigError);
}

TEST_CASE("CEC2014: the known optimum is f* = 100 i at the first shift vector") {
    for (unsigned id = 1; id <= 30; ++id) {
        INFO("cec2014-f" << id);
        const CecProblem problem(CecSuite::cec2014, id, 10);
        const auto optimum = problem.known_optimum();
        REQUIRE(optimum);
        CHECK(optimum->value == 100.0 * id);
        REQUIRE(optimum->location);
        REQUIRE(optimum->location->size() == 10);
        const double at_optimum = problem.evaluate(as_span(*optimum->location));
        CHECK(at_optimum == Approx(optimum->value).margin(1e-6));
        CHECK(problem.bounds().lower[0] == -100.0);
        CHECK(problem.bounds().upper[9] == 100.0);
    }
}

TEST_CASE("CEC2013: f* is -1400 ... -100, 100 ... 1400 and random points lie above it") {
    Random random(5);
    for (unsigned id = 1; id <= 28; ++id) {
        INFO("cec2013-f" << id);
        const CecProblem problem(CecSuite::cec2013, id, 10);
        const auto optimum = problem.known_optimum();
        REQUIRE(optimum);
        CHECK(optimum->value == (id <= 14 ? -1500.0 + 100 * id : 100.0 * (id - 14)));
        CHECK_FALSE(optimum->location);  // pagmo does not expose CEC2013's shift
        Vector x(10);
        for (int sample = 0; sample < 20; ++sample) {
            for (Eigen::Index d = 0; d < 10; ++d)
                x[d] = random.uniform(-100.0, 100.0);
            CHECK(problem.evaluate(as_span(x)) > optimum->value);
        }
    }
}

TEST_CASE("the error term is f - f*, and copies evaluate alike") {
    const CecProblem problem(CecSuite::cec2014, 4, 2);
    const std::vector<double> x = {10.0, -20.0};
    const Evaluation e = problem.terms(x);
    REQUIRE(e.terms.size() == 1);
    CHECK(e.terms[0].name == "error");
    CHECK(e.terms[0].value == e.fitness - 400.0);
    const CecProblem copy = problem;
    CHECK(copy.evaluate(x) == problem.evaluate(x));
    CHECK(copy.name() == "cec2014-f4");
}

TEST_CASE("starling's own pso on cec2014-f1 through the registry: finite errors, optimum known") {
    Registry registry;
    encodings::register_components(registry);
    algorithms::register_components(registry);
    pagmo_bridge::register_components(registry);
    const AnyProblem problem = make_cec("cec2014-f1", 10);
    const AlgorithmEntry& pso = registry.algorithm("pso");
    const AnyOptimizer optimizer =
        pso.make(resolve_parameters(pso.info, {{"population", std::int64_t(20)}}, {"test", "pso"}),
                 registry);
    const RunResult result = run_bridged(problem, optimizer, evaluations(2000), 4);
    REQUIRE(problem.known_optimum());
    CHECK(problem.known_optimum()->value == 100.0);
    REQUIRE(result.evaluation.terms.size() == 1);
    const double error = result.evaluation.terms[0].value;
    CHECK(std::isfinite(error));
    CHECK(error > 0.0);
    CHECK(error == Approx(result.best_fitness - 100.0));
    CHECK(result.evaluations == 2000);
}
