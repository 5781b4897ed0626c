// Scenario files: the shipped ones load and resolve; bad ones give clear errors naming the file
// and the key; units convert between pixels and metres.

#include "path_planning_support.hpp"
#include "shared_data.hpp"

#include "starling/core/error.hpp"
#include "starling/path_planning/problem/uav_path_problem.hpp"
#include "starling/path_planning/register.hpp"

#include <fmt/format.h>

using namespace starling;
using namespace starling::path_planning;

namespace {

// A small valid scenario on flat ground; `extra` is appended (YAML), `threats` replaces the
// threat list.
std::string flat_scenario(const std::string& start = "[100, 100, 150]",
                          const std::string& goal = "[900, 900, 150]",
                          const std::string& threats = "[{x: 500, y: 500, radius: 100}]",
                          const std::string& extra = "") {
    return fmt::format(
        "terrain: {{type: flat, height: 10, width: 1000, depth: 1000, resolution: 10}}\n"
        "start: {}\ngoal: {}\nnodes: 5\naltitude: {{min: 100, max: 200}}\nthreats: {}\n{}",
        start, goal, threats, extra);
}

std::string error_of(const std::filesystem::path& file) {
    try {
        make_uav_path_problem(file);
    } catch (const ConfigError& e) {
        return e.what();
    } catch (const std::exception& e) {
        FAIL("not a ConfigError: " << e.what());
    }
    FAIL("no error for " << file.string());
    return "";
}

}  // namespace

TEST_CASE("a scenario file resolves into a model", "[path_planning][scenario]") {
    testing::TemporaryFolder folder;
    const auto file = folder.write("flat.yaml", flat_scenario());
    const UavPathProblem problem = make_uav_path_problem(file);
    const PathModel& m = problem.model();
    CHECK(m.mode == CostMode::safe);
    CHECK(m.scenario_name == "flat");
    CHECK(m.nodes == 5);
    CHECK(problem.dimension() == 9);
    CHECK(m.x_max == 1000.0);
    CHECK(m.threats.size() == 1);
    CHECK(m.ground_clearance == m.drone_size);  // the default
    CHECK(m.turn_threshold == 0.0);             // the paper's F4: every degree counts
    // The nodes argument overrides the file; so does the mode.
    CHECK(make_uav_path_problem(file, std::nullopt, 22).dimension() == 60);
    const UavPathProblem as_reference = make_uav_path_problem(file, CostMode::reference);
    CHECK(as_reference.model().mode == CostMode::reference);
    CHECK(as_reference.model().start[0] == Approx(100.0 / 10 + 1));  // metres -> pixels
    CHECK(as_reference.model().turn_threshold == 45.0);
}

TEST_CASE("bad scenarios give clear errors naming the file and the key",
          "[path_planning][scenario]") {
    testing::TemporaryFolder folder;
    SECTION("start inside a threat") {
        const auto file = folder.write("inside.yaml", flat_scenario("[520, 480, 150]"));
        const std::string e = error_of(file);
        CHECK_THAT(e, Catch::Contains("inside.yaml") && Catch::Contains("'start'") &&
                          Catch::Contains("inside threat 1"));
    }
    SECTION("goal off the map") {
        const auto file =
            folder.write("off.yaml", flat_scenario("[100, 100, 150]", "[1200, 900, 150]"));
        const std::string e = error_of(file);
        CHECK_THAT(e, Catch::Contains("off.yaml") && Catch::Contains("'goal'") &&
                          Catch::Contains("off the map"));
    }
    SECTION("goal under the ground") {
        const auto file =
            folder.write("low.yaml", flat_scenario("[100, 100, 150]", "[900, 900, 0]"));
        CHECK_THAT(error_of(file),
                   Catch::Contains("'goal'") && Catch::Contains("above the ground"));
    }
    SECTION("missing DEM") {
        const auto file = folder.write(
            "nodem.yaml",
            "terrain: {type: dem, file: no-such-dem.tif}\nstart: [1, 1, 150]\ngoal: [5, 5, 150]\n");
        const std::string e = error_of(file);
        CHECK_THAT(e, Catch::Contains("nodem.yaml") && Catch::Contains("terrain.file") &&
                          Catch::Contains("no-such-dem.tif") && Catch::Contains("not found"));
    }
    SECTION("unknown key") {
        const auto file = folder.write("typo.yaml", flat_scenario() + "threat_list: []\n");
        CHECK_THAT(error_of(file), Catch::Contains("typo.yaml") && Catch::Contains("threat_list") &&
                                       Catch::Contains("unknown key"));
    }
    SECTION("unknown key inside a threat") {
        const auto file = folder.write(
            "radius.yaml",
            flat_scenario("[100, 100, 150]", "[900, 900, 150]", "[{x: 500, y: 500, raduis: 100}]"));
        CHECK_THAT(error_of(file), Catch::Contains("threats[0].raduis"));
    }
    SECTION("a key that is a mapping") {
        const auto file = folder.write(
            "brace.yaml",
            flat_scenario("[100, 100, 150]", "[900, 900, 150]", "[{x: 500, {y: 500}: 1}]"));
        CHECK_THAT(error_of(file), Catch::Contains("brace.yaml") &&
                                       Catch::Contains("'threats[0]'") &&
                                       Catch::Contains("is a mapping"));
    }
    SECTION("a value of the wrong type") {
        const auto file = folder.write("type.yaml", flat_scenario("[100, 100]"));
        CHECK_THAT(error_of(file), Catch::Contains("'start'") && Catch::Contains("3 numbers"));
    }
    SECTION("cost settings in reference mode") {
        const auto file = folder.write(
            "refcost.yaml", flat_scenario() + "mode: reference\ncost: {weights: [1, 1, 1, 1]}\n");
        CHECK_THAT(error_of(file), Catch::Contains("'cost'") && Catch::Contains("reference mode"));
    }
    SECTION("missing file") {
        CHECK_THAT(error_of(folder.path() / "absent.yaml"),
                   Catch::Contains("absent.yaml") && Catch::Contains("not found"));
    }
    SECTION("invalid YAML") {
        const auto file = folder.write("broken.yaml", "start: [1, 2\n");
        CHECK_THAT(error_of(file), Catch::Contains("broken.yaml") && Catch::Contains("YAML"));
    }
}

TEST_CASE("a threat with a height can be overflown at the start", "[path_planning][scenario]") {
    testing::TemporaryFolder folder;
    // The start is inside the footprint of a 50 m tall threat but 150 m above the ground.
    const auto file =
        folder.write("over.yaml", flat_scenario("[500, 500, 150]", "[900, 900, 150]",
                                                "[{x: 520, y: 500, radius: 100, height: 50}]"));
    const UavPathProblem problem = make_uav_path_problem(file);
    REQUIRE(problem.model().threats[0].top);
    CHECK(*problem.model().threats[0].top == Approx(10.0 + 50.0));  // ground 10 m + 50 m
    // Reference mode ignores heights (the public code does), so there it is inside.
    CHECK_THROWS_WITH(make_uav_path_problem(file, CostMode::reference),
                      Catch::Contains("inside threat 1"));
}

TEST_CASE("every shipped scenario loads and resolves into a model", "[path_planning][scenario]") {
    const auto folder = testing::source_path("configs/scenarios");
    const bool have_dem =
        std::filesystem::exists(testing::shared_dir() / "data/ChrismasTerrain.tif");
    std::size_t loaded = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        if (entry.path().extension() != ".yaml") continue;
        const Scenario s = load_scenario(entry.path());
        if (s.terrain.kind == TerrainKind::dem && !have_dem) continue;
        INFO(entry.path().string());
        const UavPathProblem problem(build_path_model(s));
        CHECK(problem.model().scenario_name == entry.path().stem().string());
        ++loaded;
    }
    CHECK(loaded >= (have_dem ? 17u : 8u));
}

TEST_CASE("christmas-ref in safe mode: pixels become metres", "[path_planning][scenario]") {
    if (testing::require_shared_file("data/ChrismasTerrain.tif").empty()) return;
    const UavPathProblem p = make_uav_path_problem(
        testing::source_path("configs/scenarios/christmas-ref.yaml"), CostMode::safe);
    const PathModel& m = p.model();
    CHECK(m.start[0] == Approx((200 - 1) * 5.0));
    CHECK(m.start[1] == Approx((879 - 100) * 5.0));
    CHECK(m.threats[0].radius == Approx(400.0));
    CHECK(m.drone_size == Approx(5.0));
    CHECK(m.danger_distance == Approx(50.0));
    CHECK(m.x_max == Approx(1044 * 5.0));
    // The ground under the start agrees between the two lookups at a pixel centre.
    const UavPathProblem ref =
        make_uav_path_problem(testing::source_path("configs/scenarios/christmas-ref.yaml"));
    CHECK(*m.ground(m.start[0], m.start[1]) == Approx(216.92611694335938));
    CHECK(*ref.model().ground(200, 100) == 216.92611694335938);
}

TEST_CASE("uav-path labels depend on the parameters alone", "[path_planning][scenario]") {
    Registry registry;
    register_components(registry);
    const ProblemEntry& entry = registry.problem("uav-path");
    auto label = [&](std::int64_t nodes) {
        const ParameterSet p = resolve_parameters(
            entry.info, {{"scenario", std::string("some/dir/christmas-1.yaml")}, {"nodes", nodes}},
            {"test", ""});
        return entry.default_label(p);
    };
    CHECK(label(0) == "christmas-1");
    CHECK(label(22) == "christmas-1-n22");
    CHECK_THROWS_AS(resolve_parameters(entry.info, {}, {"test", ""}), ConfigError);  // scenario
}
