// The registered benchmark problems: names, parameters, and errors that name the parameter.

#include "starling/core/error.hpp"
#include "starling/core/registry.hpp"
#include "starling/problems/benchmark.hpp"
#include "starling/problems/register.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <string>

using namespace starling;

TEST_CASE("the ten benchmark functions are registered with the common parameters") {
    Registry registry;
    problems::register_components(registry);
    const std::set<std::string> expected = {"sphere",   "ellipsoid",      "rosenbrock", "rastrigin",
                                            "ackley",   "griewank",       "schwefel",   "levy",
                                            "zakharov", "styblinski-tang"};
    std::set<std::string> names;
    for (const auto& [name, entry] : registry.problems()) {
        names.insert(name);
        INFO(name);
        CHECK(!entry.info.summary.empty());
        CHECK(entry.info.summary.find('\n') == std::string::npos);
        for (const char* parameter :
             {"dimension", "shift", "shift_seed", "optimum", "rotation", "rotation_seed"})
            CHECK(entry.info.find(parameter) != nullptr);
        const ParameterSet defaults = default_parameters(entry.info);
        CHECK(defaults.integer("dimension") == 10);
        CHECK(defaults.text("shift") == "none");
        CHECK(defaults.text("rotation") == "none");
        const AnyProblem problem = entry.make(defaults, {});
        CHECK(problem.name() == name);
        CHECK(problem.dimension() == 10);
    }
    CHECK(names == expected);
}

TEST_CASE("dimension 0, and below a function's own limit, is a ConfigError naming 'dimension'") {
    Registry registry;
    problems::register_components(registry);
    const ConfigLocation where{"experiment.yaml", "problems[0]"};
    auto expect_error = [&](const std::string& name, std::int64_t dimension) {
        try {
            resolve_parameters(registry.problem(name).info, {{"dimension", dimension}}, where);
            FAIL("no error");
        } catch (const ConfigError& e) {
            CHECK(e.where().key == "problems[0].dimension");
            CHECK_THAT(e.what(), Catch::Contains("experiment.yaml"));
        }
    };
    expect_error("sphere", 0);
    expect_error("rosenbrock", 1);
    expect_error("ellipsoid", 1);
    expect_error("levy", std::int64_t(problems::max_dimension) + 1);
    CHECK_NOTHROW(resolve_parameters(registry.problem("rosenbrock").info,
                                     {{"dimension", std::int64_t(2)}}, where));
}

TEST_CASE("a benchmark reports its error term, known optimum and metadata") {
    Registry registry;
    problems::register_components(registry);
    const ProblemEntry& entry = registry.problem("styblinski-tang");
    const AnyProblem p = entry.make(resolve_parameters(entry.info,
                                                       {{"dimension", std::int64_t(4)},
                                                        {"shift", std::string("random")},
                                                        {"shift_seed", std::int64_t(11)}},
                                                       {}),
                                    {});
    const std::vector<double> x = {1.0, 2.0, -1.0, 0.5};
    const Evaluation e = p.terms(x);
    REQUIRE(e.terms.size() == 1);
    CHECK(e.terms[0].name == "error");
    CHECK(e.fitness == p.evaluate(x));
    CHECK(e.terms[0].value == Approx(e.fitness - p.known_optimum()->value).epsilon(1e-15));
    CHECK(e.terms[0].value > 0.0);

    const nlohmann::json m = p.metadata();
    CHECK(m["function"] == "styblinski-tang");
    CHECK(m["dimension"] == 4);
    CHECK(m["shift"]["kind"] == "random");
    CHECK(m["shift"]["seed"] == 11);
    CHECK(m["rotation"]["kind"] == "none");
    CHECK(m["optimum"]["value"].get<double>() == p.known_optimum()->value);
    CHECK(m["optimum"]["location"].size() == 4);
}
