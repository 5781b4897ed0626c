// The experiment YAML: what it resolves to, and the errors a bad file gives (file, key, and
// what was expected).

#include "experiment_fixtures.hpp"

#include <catch2/catch.hpp>

using namespace starling;
using starling::testing::parse_text;
using starling::testing::test_registry;

namespace {

std::string error_of(const std::string& text) {
    try {
        parse_text(text, test_registry(), "configs/experiments/bad.yaml");
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "no error";
}

const std::string base = "problems: [quadratic]\nalgorithms: [pso]\n";

}  // namespace

TEST_CASE("terminations: the algorithm's own, else the problem's, else the experiment's",
          "[experiments][yaml]") {
    const Experiment e = parse_text(R"(
termination: {iterations: 7}
runs: 2
problems:
  - {name: quadratic, label: d4}
  - {name: quadratic, label: d8, dimension: 8, termination: {evaluations: 80000}}
algorithms:
  - {name: pso, population: 10}
  - {name: spso, label: de-like, population: 10, termination: {iterations: 1000}}
)",
                                    test_registry());
    const auto runs = expand_runs(e);
    REQUIRE(runs.size() == 8);
    auto termination_of = [&](std::size_t p, std::size_t a) {
        for (const auto& r : runs)
            if (r.problem == p && r.algorithm == a) return run_termination(e, r);
        FAIL("no such run");
        return Termination{};
    };
    CHECK(termination_of(0, 0).iterations == 7u);       // experiment's
    CHECK(termination_of(1, 0).evaluations == 80000u);  // problem's, whole
    CHECK_FALSE(termination_of(1, 0).iterations);
    CHECK(termination_of(0, 1).iterations == 1000u);  // algorithm's own
    CHECK(termination_of(1, 1).iterations == 1000u);  // beats the problem's
    CHECK_FALSE(termination_of(1, 1).evaluations);
    // The resolved JSON (the manifest's) records all three.
    const auto j = to_json(e);
    CHECK(j["problems"][0]["termination"].is_null());
    CHECK(j["problems"][1]["termination"]["evaluations"] == 80000);
    CHECK(j["algorithms"][1]["own_termination"] == true);
    CHECK(j["algorithms"][0]["own_termination"] == false);
}

TEST_CASE("statistics settings, trace thinning, description and 64-bit seeds",
          "[experiments][yaml]") {
    const Experiment defaults = parse_text(base, test_registry());
    CHECK(defaults.statistics.reference == "pso");  // the first algorithm
    CHECK(defaults.statistics.alpha == 0.05);
    CHECK(defaults.statistics.metric == "fitness");
    CHECK_FALSE(defaults.statistics.zero_below);
    CHECK(defaults.trace_every == 1);

    const Experiment e = parse_text(R"(
description: two swarms
seed: 18446744073709551615
trace_every: 10
statistics: {reference: spso, alpha: 0.01, metric: error, zero_below: 1e-8}
problems: [quadratic]
algorithms: [pso, spso]
)",
                                    test_registry());
    CHECK(e.description == "two swarms");
    CHECK(e.seed == 18446744073709551615ULL);
    CHECK(e.trace_every == 10);
    CHECK(e.statistics.reference == "spso");
    CHECK(e.statistics.alpha == 0.01);
    CHECK(e.statistics.metric == "error");
    CHECK(e.statistics.zero_below == 1e-8);
    const auto j = to_json(e);
    CHECK(j["statistics"]["zero_below"] == 1e-8);
    CHECK(j["seed"] == 18446744073709551615ULL);
    // The file is recorded with its absolute path.
    CHECK(std::filesystem::path(j["file"].get<std::string>()).is_absolute());
}

TEST_CASE("bad experiment files name the file, the key and what was expected",
          "[experiments][yaml]") {
    // Every message names the file.
    CHECK_THAT(error_of(base + "colour: red\n"),
               Catch::Contains("configs/experiments/bad.yaml") && Catch::Contains("'colour'") &&
                   Catch::Contains("expected one of") && Catch::Contains("statistics"));
    CHECK_THAT(error_of(base + "seed: -3\n"), Catch::Contains("'seed'") &&
                                                  Catch::Contains("whole number >= 0") &&
                                                  Catch::Contains("-3"));
    CHECK_THAT(error_of(base + "seed: 99999999999999999999\n"),
               Catch::Contains("'seed'") && Catch::Contains("2^64"));
    CHECK_THAT(error_of(base + "runs: 2.5\n"), Catch::Contains("'runs'") &&
                                                   Catch::Contains("whole number >= 1") &&
                                                   Catch::Contains("2.5"));
    CHECK_THAT(error_of(base + "trace_every: 0\n"),
               Catch::Contains("'trace_every'") && Catch::Contains(">= 1"));
    CHECK_THAT(error_of(base + "statistics: {reference: qpso}\n"),
               Catch::Contains("statistics.reference") && Catch::Contains("'qpso'") &&
                   Catch::Contains("pso"));
    CHECK_THAT(error_of(base + "statistics: {alpha: 5}\n"),
               Catch::Contains("statistics.alpha") && Catch::Contains("(0, 1)"));
    CHECK_THAT(error_of(base + "statistics: {metric: speed}\n"),
               Catch::Contains("statistics.metric") && Catch::Contains("fitness, error"));
    CHECK_THAT(error_of(base + "statistics: {zero_below: -1}\n"),
               Catch::Contains("statistics.zero_below") && Catch::Contains(">= 0"));
    CHECK_THAT(error_of(base + "statistics: {referense: pso}\n"),
               Catch::Contains("statistics.referense") && Catch::Contains("reference"));
    CHECK_THAT(error_of("problems: [{name: quadratic, termination: {evaluations: 0}}]\n"
                        "algorithms: [pso]\n"),
               Catch::Contains("problems[0].termination.evaluations") &&
                   Catch::Contains("whole number >= 1"));
    CHECK_THAT(error_of("termination: {evaluations: 2e107}\nproblems: [quadratic]\n"
                        "algorithms: [pso]\n"),
               Catch::Contains("termination.evaluations") && Catch::Contains("2^53"));
    CHECK_THAT(error_of("problems: [quadratic]\nalgorithms: [{name: pso, population: 1}]\n"),
               Catch::Contains("algorithms[0].population") && Catch::Contains("out of range"));
    CHECK_THAT(error_of("problems: [quadratic]\nalgorithms: [{name: pso, popsize: 10}]\n"),
               Catch::Contains("algorithms[0].popsize") && Catch::Contains("population"));
    CHECK_THAT(error_of("problems: [quadratic]\nalgorithms: [{name: psoo}]\n"),
               Catch::Contains("unknown algorithm 'psoo'") && Catch::Contains("spso"));
    CHECK_THAT(error_of("problems: [quadratic]\nalgorithms: [pso, pso]\n"),
               Catch::Contains("algorithms[1]") && Catch::Contains("used twice"));
    CHECK_THAT(error_of("problems: quadratic\nalgorithms: [pso]\n"),
               Catch::Contains("'problems'") && Catch::Contains("non-empty list"));
    CHECK_THAT(error_of("problems: [quadratic]\n"),
               Catch::Contains("'algorithms'") && Catch::Contains("non-empty list"));
    // A key that is itself a mapping (a stray brace; found by fuzzing, which saw yaml-cpp's bare
    // "bad conversion" escape): refused naming the entry and where the key is.
    CHECK_THAT(error_of("problems: [quadratic]\nalgorithms: [pso, {name: de, {evaluations: 9}}]\n"),
               Catch::Contains("key 'algorithms[1]'") && Catch::Contains("line 2, column 30") &&
                   Catch::Contains("is a mapping"));
    CHECK_THAT(error_of(base + "statistics: {[alpha]: 0.1}\n"),
               Catch::Contains("key 'statistics'") && Catch::Contains("is a list"));
}

TEST_CASE("an unreadable experiment file is named in its error", "[experiments][yaml]") {
    testing::TemporaryDirectory dir;
    const auto file = dir / "broken.yaml";
    testing::write_text(file, "problems: [quadratic\nalgorithms: [pso]\n");
    try {
        load_experiment(file, test_registry());
        FAIL("no error");
    } catch (const ConfigError& e) {
        CHECK_THAT(e.what(), Catch::Contains("broken.yaml") && Catch::Contains("not valid YAML") &&
                                 Catch::Contains("line"));
    }
    CHECK_THROWS_WITH(load_experiment(dir / "absent.yaml", test_registry()),
                      Catch::Contains("absent.yaml") && Catch::Contains("not found"));
}
