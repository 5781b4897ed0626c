#include "starling/experiment/experiment.hpp"
#include "starling/core/encodings/register.hpp"

#include <yaml-cpp/yaml.h>
#include <catch2/catch.hpp>

using namespace starling;

namespace {

struct Box {
    Bounds box;
    std::string name() const { return "box"; }
    std::size_t dimension() const { return box.size(); }
    const Bounds& bounds() const { return box; }
    double evaluate(std::span<const double> x) const { return x[0]; }
};
struct Idle {
    std::string name() const { return "idle"; }
    void optimize(Run&) const {}
};

Registry test_registry() {
    Registry r;
    encodings::register_components(r);
    r.add(ProblemEntry{{"box", "a box", {integer_parameter("dimension", 3, 1, 100, "size")}},
                       [](const ParameterSet& p, const ProblemContext&) {
                           return AnyProblem(
                               Box{Bounds::uniform(std::size_t(p.integer("dimension")), 0, 1)});
                       }});
    r.add(AlgorithmEntry{
        {"idle", "does nothing", {integer_parameter("population", 10, 1, 1000, "n")}},
        "spherical-chain",
        "",
        [](const ParameterSet&, const Registry&) { return AnyOptimizer(Idle{}); }});
    return r;
}

Experiment parse(const std::string& text) {
    return parse_experiment(YAML::Load(text), "exp.yaml", test_registry());
}

std::string error_of(const std::string& text) {
    try {
        parse(text);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST_CASE("an experiment resolves names, parameters, encodings and terminations", "[experiment]") {
    const auto e = parse(R"(
seed: 9
runs: 3
termination: {evaluations: 500}
problems:
  - {name: box, dimension: 6}
  - {name: box, label: small, dimension: 2}
algorithms:
  - idle
  - {name: idle, label: cartesian-idle, population: 20, encoding: cartesian, termination: {iterations: 4}}
)");
    CHECK(e.name == "exp");
    CHECK(e.seed == 9);
    REQUIRE(e.problems.size() == 2);
    CHECK(e.problems[0].label == "box");
    CHECK(e.problems[0].parameters.integer("dimension") == 6);
    CHECK(e.problems[1].label == "small");
    REQUIRE(e.algorithms.size() == 2);
    CHECK(e.algorithms[0].encoding == "spherical-chain");
    CHECK(e.algorithms[0].parameters.integer("population") == 10);
    CHECK(e.algorithms[0].termination.evaluations == 500u);
    CHECK(e.algorithms[1].encoding == "cartesian");
    CHECK(e.algorithms[1].termination.iterations == 4u);
    CHECK_FALSE(e.algorithms[1].termination.evaluations);
    const auto runs = expand_runs(e);
    REQUIRE(runs.size() == 12);
    CHECK(runs[5].problem == 0);
    CHECK(runs[5].algorithm == 1);
    CHECK(runs[5].run == 2);
    CHECK(runs[5].seed == derive_seed(9, "box", "cartesian-idle", 2));
    const auto j = to_json(e);
    CHECK(j["algorithms"][0]["encoding"]["parameters"]["convention"] == "auto");
}

TEST_CASE("bad experiments give errors naming the file, key and what was expected",
          "[experiment]") {
    const std::string base = "problems: [box]\nalgorithms: [idle]\n";
    CHECK_THAT(error_of(base + "colour: red\n"), Catch::Contains("exp.yaml") &&
                                                     Catch::Contains("'colour'") &&
                                                     Catch::Contains("unknown key"));
    CHECK_THAT(error_of("problems: [boks]\nalgorithms: [idle]\n"),
               Catch::Contains("unknown problem 'boks'") && Catch::Contains("box"));
    CHECK_THAT(error_of("problems: [box]\nalgorithms: [pso]\n"),
               Catch::Contains("unknown algorithm 'pso'") && Catch::Contains("idle"));
    CHECK_THAT(error_of("problems: [{name: box, dimension: 0}]\nalgorithms: [idle]\n"),
               Catch::Contains("problems[0].dimension") && Catch::Contains("[1, 100]"));
    CHECK_THAT(error_of("problems: [{name: box, dimensions: 3}]\nalgorithms: [idle]\n"),
               Catch::Contains("problems[0].dimensions") && Catch::Contains("dimension"));
    CHECK_THAT(error_of(base + "runs: many\n"),
               Catch::Contains("'runs'") && Catch::Contains("many"));
    CHECK_THAT(error_of(base + "runs: 0\n"), Catch::Contains("'runs'"));
    CHECK_THAT(error_of(base + "termination: {evals: 3}\n"),
               Catch::Contains("termination.evals") && Catch::Contains("evaluations"));
    CHECK_THAT(error_of(base + "termination: {}\n"), Catch::Contains("at least one"));
    CHECK_THAT(error_of("problems: [box]\nalgorithms: [{name: idle, encoding: polar}]\n"),
               Catch::Contains("unknown encoding 'polar'") && Catch::Contains("spherical-chain"));
    CHECK_THAT(
        error_of("problems: [box]\nalgorithms: [{name: idle, encoding: {name: spherical-chain, "
                 "convention: left}}]\n"),
        Catch::Contains("encoding.convention") && Catch::Contains("reference"));
    CHECK_THAT(error_of("problems: [box, box]\nalgorithms: [idle]\n"),
               Catch::Contains("used twice"));
    CHECK_THAT(error_of("algorithms: [idle]\n"), Catch::Contains("'problems'"));
}

TEST_CASE("a missing or malformed file is reported with its name", "[experiment]") {
    CHECK_THROWS_WITH(load_experiment("/nonexistent/exp.yaml", test_registry()),
                      Catch::Contains("/nonexistent/exp.yaml") && Catch::Contains("not found"));
}

TEST_CASE("the constraint rule and initialization are set per experiment or per algorithm",
          "[experiment][constraints]") {
    const auto e = parse(R"(
constraints: penalty
penalty_weight: 25
problems: [box]
algorithms:
  - {name: idle, label: inherits}
  - {name: idle, label: own, constraints: death, initialization: uniform}
)");
    const RunSettings inherits = run_settings(e.algorithms[0].parameters);
    CHECK(inherits.constraints.rule == ConstraintRule::penalty);
    CHECK(inherits.constraints.penalty_weight == 25.0);
    CHECK(inherits.initialization == Initialization::problem);  // the registry's default
    const RunSettings own = run_settings(e.algorithms[1].parameters);
    CHECK(own.constraints.rule == ConstraintRule::death);
    CHECK(own.initialization == Initialization::uniform);

    const auto defaults = parse("problems: [box]\nalgorithms: [idle]\n");
    CHECK(run_settings(defaults.algorithms[0].parameters).constraints.rule == ConstraintRule::deb);
}

TEST_CASE("a bad constraint rule or penalty weight names the file and key",
          "[experiment][constraints]") {
    CHECK_THAT(error_of("constraints: soft\nproblems: [box]\nalgorithms: [idle]\n"),
               Catch::Contains("exp.yaml") && Catch::Contains("constraints") &&
                   Catch::Contains("unknown value 'soft'"));
    CHECK_THAT(error_of("problems: [box]\nalgorithms: [{name: idle, penalty_weight: -2}]\n"),
               Catch::Contains("exp.yaml") && Catch::Contains("algorithms[0].penalty_weight") &&
                   Catch::Contains("out of range"));
    CHECK_THAT(error_of("penalty_weight: .nan\nproblems: [box]\nalgorithms: [idle]\n"),
               Catch::Contains("exp.yaml") && Catch::Contains("key 'penalty_weight'") &&
                   Catch::Contains("cannot read '.nan'"));
}
