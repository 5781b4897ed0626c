// Every optimizer the registry holds is described (summary, reference, a meaning for every
// parameter), has a default for every parameter and builds from its defaults (the `starling
// list` view of the registry); the built-in ones keep the paper's defaults where the paper gives
// them, and read every parameter into their settings by name.

#include "algorithm_testing.hpp"

#include "starling/algorithms/cmaes.hpp"
#include "starling/algorithms/pso.hpp"
#include "starling/algorithms/spso_plus.hpp"

#include <catch2/catch.hpp>

using namespace starling;
using namespace starling::testing;

TEST_CASE("every registered algorithm is described and builds from its defaults",
          "[algorithms][registry]") {
    // The ten built-in names (pso, spso, spso-plus, theta-pso, qpso, ga, de, abc, cmaes and
    // lshade: eight classes) and the tests' throw-away one, at least.
    REQUIRE(registered_algorithms().size() >= 11);
    const std::string name = GENERATE(from_range(registered_algorithms()));
    INFO(name);
    const AlgorithmEntry& entry = test_registry().algorithm(name);
    CHECK_FALSE(entry.info.summary.empty());
    CHECK_FALSE(entry.reference.empty());
    CHECK_FALSE(entry.info.parameters.empty());  // the run's own settings at least
    for (const ParameterSpec& p : entry.info.parameters) {
        INFO(p.name);
        CHECK_FALSE(p.help.empty());
        CHECK(p.default_value.has_value());  // nothing required: every algorithm runs as listed
    }
    const AnyOptimizer optimizer = entry.make(default_parameters(entry.info), test_registry());
    CHECK_FALSE(optimizer.empty());
}

TEST_CASE("defaults are the paper's where it gives them", "[algorithms][registry]") {
    const auto default_of = [](const std::string& algorithm, const std::string& parameter) {
        return default_parameters(test_registry().algorithm(algorithm).info).value(parameter);
    };
    // Section 5.1: 500 particles for every PSO variant; section 5.3: DE with 100 individuals.
    for (const char* pso : {"pso", "spso", "theta-pso", "qpso"})
        CHECK(std::get<std::int64_t>(default_of(pso, "population")) == 500);
    CHECK(std::get<double>(default_of("pso", "w")) == 1.0);
    CHECK(std::get<double>(default_of("pso", "w_damping")) == 0.98);
    CHECK(std::get<std::int64_t>(default_of("de", "population")) == 100);
    // Sun et al.'s linear schedule for QPSO.
    CHECK(std::get<double>(default_of("qpso", "beta_start")) == 1.0);
    CHECK(std::get<double>(default_of("qpso", "beta_end")) == 0.5);
    CHECK(test_registry().algorithm("spso").default_encoding == "spherical-chain");
    CHECK(test_registry().algorithm("theta-pso").default_encoding == "phase-angle");
}

TEST_CASE("settings are read from the parameters by name, defaults from the specs",
          "[algorithms][registry]") {
    using algorithms::Pso;
    // A default-constructed Settings holds the specs' defaults (there are no others).
    const Pso::Settings defaults;
    CHECK(defaults.population == 500);
    CHECK(defaults.inertia == 1.0);
    CHECK(defaults.inertia_damping == 0.98);
    CHECK(defaults.asynchronous);
    // Each field comes from the parameter of its name, whatever the order of the list.
    const ParameterSet p = resolve_parameters({"pso", "", Pso::parameters()},
                                              {{"w", 0.7},
                                               {"w_damping", 0.9},
                                               {"c1", 1.1},
                                               {"c2", 1.9},
                                               {"update", std::string("synchronous")}},
                                              ConfigLocation{"test", "pso"});
    const Pso::Settings s(p);
    CHECK(s.inertia == 0.7);
    CHECK(s.inertia_damping == 0.9);
    CHECK(s.c1 == 1.1);
    CHECK(s.c2 == 1.9);
    CHECK_FALSE(s.asynchronous);
    // The mechanisms spso-plus switches, and CMA-ES's two choices.
    const algorithms::SpsoPlus::Settings plus(
        resolve_parameters({"spso-plus", "", algorithms::SpsoPlus::parameters()},
                           {{"w_end", 0.3},
                            {"inertia", std::string("damped")},
                            {"local_search_evaluations", std::int64_t(9)}},
                           ConfigLocation{"test", "spso-plus"}));
    CHECK(plus.inertia_end == 0.3);
    CHECK(plus.inertia_schedule == algorithms::SpsoPlus::Inertia::damped);
    CHECK(plus.local_search_evaluations == 9);
    CHECK(algorithms::SpsoPlus::Settings().local_search_evaluations == 50);  // the spec's
    const algorithms::Cmaes::Settings cmaes(resolve_parameters(
        {"cmaes", "", algorithms::Cmaes::parameters()},
        {{"initial_mean", std::string("centre")}, {"restarts", std::string("ipop")}},
        ConfigLocation{"test", "cmaes"}));
    CHECK_FALSE(cmaes.random_start);
    CHECK(cmaes.ipop);
}

TEST_CASE("inconsistent settings are refused with the parameter's name", "[algorithms][registry]") {
    CHECK_THROWS_WITH(
        make_algorithm("ga", {{"population", std::int64_t(10)}, {"elites", std::int64_t(10)}}),
        Catch::Contains("elites"));
    CHECK_THROWS_WITH(make_algorithm("lshade", {{"initial_population", std::int64_t(5)},
                                                {"min_population", std::int64_t(8)}}),
                      Catch::Contains("min_population"));
    CHECK_THROWS_WITH(make_algorithm("cmaes", {{"population", std::int64_t(1)}}),
                      Catch::Contains("population"));
    // Ranges are checked by the framework, with the algorithm named.
    CHECK_THROWS_WITH(make_algorithm("de", {{"population", std::int64_t(3)}}),
                      Catch::Contains("population"));
}
