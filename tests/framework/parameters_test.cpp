#include "starling/core/parameters.hpp"
#include "starling/core/run_settings.hpp"

#include <nlohmann/json.hpp>

#include <yaml-cpp/yaml.h>
#include <catch2/catch.hpp>

using namespace starling;

namespace {
ComponentInfo example() {
    return {"example",
            "a component for tests",
            {integer_parameter("population", 50, 2, 1000, "individuals"),
             real_parameter("rate", 0.5, 0.0, 1.0, "a probability"),
             boolean_parameter("elitism", true, "keep the best"),
             choice_parameter("mode", "fast", {"fast", "slow"}, "how"),
             text_parameter("file", std::nullopt, "required text"),
             real_list_parameter("centre", std::vector<double>{}, "a point")}};
}
}  // namespace

TEST_CASE("defaults are filled and given values kept", "[parameters]") {
    const ConfigLocation where{"x.yaml", "algorithms[0]"};
    auto set =
        resolve_parameters(example(), {{"file", std::string("a.tif")}, {"rate", 0.25}}, where);
    CHECK(set.integer("population") == 50);
    CHECK(set.real("rate") == 0.25);
    CHECK(set.boolean("elitism"));
    CHECK(set.text("mode") == "fast");
    CHECK(set.text("file") == "a.tif");
    CHECK(set.real_list("centre").empty());
}

TEST_CASE("errors name the file, the key and what was expected", "[parameters]") {
    const ConfigLocation where{"exp.yaml", "algorithms[1]"};
    const auto info = example();
    auto message = [&](const std::map<std::string, ParameterValue>& given) {
        try {
            resolve_parameters(info, given, where);
        } catch (const ConfigError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string unknown = message({{"file", std::string("f")}, {"popsize", std::int64_t(3)}});
    CHECK_THAT(unknown, Catch::Contains("exp.yaml") && Catch::Contains("algorithms[1].popsize") &&
                            Catch::Contains("population"));
    const std::string range = message({{"file", std::string("f")}, {"rate", 1.5}});
    CHECK_THAT(range, Catch::Contains("algorithms[1].rate") && Catch::Contains("[0, 1]"));
    const std::string choice = message({{"file", std::string("f")}, {"mode", std::string("warp")}});
    CHECK_THAT(choice, Catch::Contains("warp") && Catch::Contains("fast, slow"));
    const std::string missing = message({});
    CHECK_THAT(missing, Catch::Contains("needs parameter 'file'"));
}

TEST_CASE("YAML and command-line text are read as the spec's type", "[parameters]") {
    const auto info = example();
    const ConfigLocation where{"f.yaml", "k"};
    CHECK(std::get<std::int64_t>(
              parameter_from_yaml(*info.find("population"), YAML::Load("1e2"), where)) == 100);
    CHECK(std::get<double>(parameter_from_text(*info.find("rate"), "0.125", where)) == 0.125);
    CHECK(std::get<bool>(parameter_from_text(*info.find("elitism"), "false", where)) == false);
    CHECK(std::get<std::vector<double>>(parameter_from_text(
              *info.find("centre"), "[1, 2.5]", where)) == std::vector<double>{1.0, 2.5});
    CHECK_THROWS_WITH(parameter_from_yaml(*info.find("population"), YAML::Load("many"), where),
                      Catch::Contains("cannot read 'many'") && Catch::Contains("f.yaml"));
    CHECK_THROWS_WITH(parameter_from_yaml(*info.find("population"), YAML::Load("2.5"), where),
                      Catch::Contains("cannot read '2.5'"));
    CHECK_THROWS_AS(parameter_from_yaml(*info.find("population"), YAML::Load("5000"), where),
                    ConfigError);
    CHECK_THROWS_AS(parameter_from_yaml(*info.find("rate"), YAML::Load("[1, 2]"), where),
                    ConfigError);
}

TEST_CASE("a component's description read back from its JSON is the same description",
          "[parameters]") {
    const ComponentInfo info{
        "every-type",
        "one parameter of each type, required and defaulted",
        {boolean_parameter("flag", true, "a boolean"),
         integer_parameter("count", 7, 1, 1e7, "an integer with bounds"),
         real_parameter("rate", 0.1, 0.0, {}, "a real bounded below only"),
         real_parameter("tiny", 1e-300, {}, {}, "a real with no bounds"),
         text_parameter("label", std::nullopt, "a required text"),
         choice_parameter("rule", "deb", {"deb", "death", "penalty"}, "a choice"),
         real_list_parameter("point", std::vector<double>{1.5, -2.0, 1.0 / 3.0}, "a list")}};
    const nlohmann::json written = to_json(info);
    const ComponentInfo read = component_info_from_json(written);
    CHECK(to_json(read) == written);
    REQUIRE(read.parameters.size() == info.parameters.size());
    CHECK(std::get<double>(*read.find("rate")->default_value) == 0.1);  // every bit
    CHECK(std::get<double>(*read.find("tiny")->default_value) == 1e-300);
    CHECK_FALSE(read.find("label")->default_value.has_value());
    CHECK_FALSE(read.find("rate")->max.has_value());

    nlohmann::json unknown = written;
    unknown["parameters"][0]["type"] = "complex";
    CHECK_THROWS_WITH(component_info_from_json(unknown), Catch::Contains("complex"));
    CHECK(parse_initialization("problem") == Initialization::problem);
    CHECK_THROWS_WITH(parse_initialization("gaussian"), Catch::Contains("gaussian"));
}
