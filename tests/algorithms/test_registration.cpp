// Every optimizer is registered under its name with the paper's defaults where the paper gives
// them, and builds from its defaults (the `starling list` view of the registry).

#include "algorithm_testing.hpp"

#include <catch2/catch.hpp>

using namespace starling;
using namespace starling::testing;

TEST_CASE("every algorithm of the issue is registered and builds from its defaults",
          "[algorithms][registry]") {
    const std::string name = GENERATE(as<std::string>{}, "pso", "spso", "theta-pso", "qpso", "ga",
                                      "de", "abc", "cmaes", "lshade");
    INFO(name);
    const AlgorithmEntry& entry = test_registry().algorithm(name);
    CHECK_FALSE(entry.info.summary.empty());
    CHECK_FALSE(entry.reference.empty());
    CHECK_FALSE(entry.info.parameters.empty());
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
