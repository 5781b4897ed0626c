// `starling evaluate` and `starling plan`, run as a user runs them.

#include "path_planning_support.hpp"
#include "shared_data.hpp"

#include "starling/path_planning/problem/uav_path_problem.hpp"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>

using namespace starling;
using starling::testing::agrees;
using starling::testing::Outcome;
using starling::testing::run_starling;
using starling::testing::slurp;

TEST_CASE("starling evaluate reproduces the reference CSV", "[path_planning][commands]") {
    const auto csv = testing::require_shared_file("data/reference/spso_reference_costs_dev.csv");
    if (csv.empty() || testing::require_shared_file("data/ChrismasTerrain.tif").empty()) return;
    testing::TemporaryFolder folder;
    const Outcome o = run_starling(
        "evaluate configs/scenarios/christmas-ref.yaml --encoding "
        "spherical-chain --genotypes '" +
            csv.string() + "'",
        folder);
    INFO(o.err);
    REQUIRE(o.status == 0);
    std::istringstream text(o.out);
    const testing::CsvTable ours = testing::read_csv_text(text);
    const testing::CsvTable theirs = testing::read_csv(csv);
    REQUIRE(ours.rows.size() == theirs.rows.size());
    REQUIRE(ours.header.front() == "id");
    REQUIRE(ours.header.back() == "feasible");
    std::size_t disagreements = 0;
    for (std::size_t row = 0; row < ours.rows.size(); ++row) {
        CHECK(ours.text(row, "id") == theirs.text(row, "id"));
        for (const std::string& column : ours.header) {
            if (column == "id" || column == "feasible") continue;
            if (!agrees(ours.number(row, column), theirs.number(row, column))) {
                ++disagreements;
                UNSCOPED_INFO("row " << row + 1 << " " << column);
            }
        }
        CHECK((ours.text(row, "feasible") == "true") == std::isfinite(theirs.number(row, "cost")));
    }
    CHECK(disagreements == 0);
}

TEST_CASE("starling plan plans on a synthetic scenario and writes CSV and JSON",
          "[path_planning][commands]") {
    testing::TemporaryFolder folder;
    const auto out = folder.path() / "plan";
    const Outcome o = run_starling(
        "plan configs/scenarios/synthetic-1.yaml --seed 3 --set "
        "population=40 --set iterations=15 --out '" +
            out.string() + "'",
        folder);
    INFO(o.out << o.err);
    REQUIRE((o.status == 0 || o.status == 3));
    CHECK_THAT(o.out, Catch::Contains("F1") && Catch::Contains("F4"));
    const testing::CsvTable path = testing::read_csv(out / "path.csv");
    CHECK(path.header == std::vector<std::string>{"index", "x", "y", "agl", "amsl"});
    CHECK(path.rows.size() == 12);
    std::ifstream json_file(out / "plan.json");
    const nlohmann::json plan = nlohmann::json::parse(json_file);
    CHECK(plan["result"]["evaluations"] == 40 + 40 * 15);
    CHECK(plan["algorithm"]["name"] == "spso");
    CHECK(plan["algorithm"]["encoding"]["name"] == "spherical-chain");
    CHECK(plan["result"]["terms"].contains("F3"));
    CHECK(plan["solution"]["path"].size() == 12);
    CHECK((o.status == 0) == plan["result"]["feasible"].get<bool>());
    std::ifstream problem_file(out / "problem.json");
    CHECK(nlohmann::json::parse(problem_file)["metadata"]["kind"] == "uav-path");

    // The same seed gives the same path.
    const auto again = folder.path() / "again";
    run_starling(
        "plan configs/scenarios/synthetic-1.yaml --seed 3 --set population=40 --set "
        "iterations=15 --out '" +
            again.string() + "'",
        folder);
    CHECK(slurp(out / "path.csv") == slurp(again / "path.csv"));
}

TEST_CASE("plan and evaluate explain themselves and reject bad input",
          "[path_planning][commands]") {
    testing::TemporaryFolder folder;
    for (const char* command : {"plan --help", "evaluate --help"}) {
        const Outcome o = run_starling(command, folder);
        CHECK(o.status == 0);
        CHECK_THAT(o.out, Catch::Contains("SCENARIO.yaml"));
    }
    const Outcome bad_key =
        run_starling("plan configs/scenarios/synthetic-1.yaml --set populaton=5", folder);
    CHECK(bad_key.status == 1);
    CHECK_THAT(bad_key.err, Catch::Contains("populaton") && Catch::Contains("population"));
    const Outcome bad_value =
        run_starling("plan configs/scenarios/synthetic-1.yaml --set population=lots", folder);
    CHECK(bad_value.status == 1);
    CHECK_THAT(bad_value.err, Catch::Contains("lots"));
    const Outcome no_scenario = run_starling("plan configs/scenarios/nothing-here.yaml", folder);
    CHECK(no_scenario.status == 1);
    CHECK_THAT(no_scenario.err,
               Catch::Contains("nothing-here.yaml") && Catch::Contains("not found"));

    const auto genotypes = folder.write("g.csv", "id,r1,psi1\n1,10,0.1\n");
    const Outcome missing_column = run_starling(
        "evaluate configs/scenarios/synthetic-1.yaml --encoding spherical-chain --genotypes '" +
            genotypes.string() + "'",
        folder);
    CHECK(missing_column.status == 1);
    CHECK_THAT(missing_column.err, Catch::Contains("phi1") && Catch::Contains("g.csv"));
    const auto text = folder.write("t.csv", "x1,y1,z1\n1,oops,150\n");
    const Outcome not_number = run_starling(
        "evaluate configs/scenarios/synthetic-1.yaml --encoding cartesian --genotypes '" +
            text.string() + "'",
        folder);
    CHECK(not_number.status == 1);
    CHECK_THAT(not_number.err, Catch::Contains("line 2") && Catch::Contains("oops"));
}

TEST_CASE(
    "starling plan exports a latitude/longitude scenario on the Christmas Island DEM in "
    "all five formats",
    "[path_planning][commands][mission]") {
    if (testing::require_shared_file("data/ChrismasTerrain.tif").empty()) return;
    testing::TemporaryFolder folder;
    const auto out = folder.path() / "mission";
    std::string exports;
    for (const char* extension : {"waypoints", "plan", "kml", "geojson", "csv"})
        exports += " --export '" + (out / "m.").string() + extension + "'";
    const Outcome o = run_starling(
        "plan configs/scenarios/christmas-geo.yaml --set population=60 --set iterations=20 "
        "--takeoff 30 --finish land" +
            exports,
        folder);
    INFO(o.out << o.err);
    REQUIRE((o.status == 0 || o.status == 3));
    for (const char* extension : {"waypoints", "plan", "kml", "geojson", "csv"}) {
        INFO(extension);
        CHECK(std::filesystem::file_size(out / (std::string("m.") + extension)) > 100);
    }
    CHECK_FALSE(std::filesystem::exists(out / "m.kml.tmp"));
    // The scenario's start and goal (configs/scenarios/christmas-geo.yaml), to 1e-7 degrees.
    const testing::CsvTable csv = testing::read_csv(out / "m.csv");
    REQUIRE(csv.rows.size() >= 2);
    CHECK(csv.number(0, "latitude") == Approx(-10.50354).margin(1e-7));
    CHECK(csv.number(0, "longitude") == Approx(105.61515).margin(1e-7));
    CHECK(csv.number(csv.rows.size() - 1, "latitude") == Approx(-10.47453).margin(1e-7));
    CHECK(csv.number(csv.rows.size() - 1, "longitude") == Approx(105.65164).margin(1e-7));
    CHECK(csv.number(0, "agl_m") == Approx(150.0));
    const std::string waypoints = slurp(out / "m.waypoints");
    CHECK_THAT(waypoints, Catch::StartsWith("QGC WPL 110\n0\t1\t0\t16\t"));
    const nlohmann::json plan = nlohmann::json::parse(slurp(out / "m.plan"));
    CHECK(plan["mission"]["items"].front()["command"] == 22);
    CHECK(plan["mission"]["items"].back()["command"] == 21);
    // The threats without a top are exclusion circles; the one with an 80 m top is not.
    const nlohmann::json& circles = plan["geoFence"]["circles"];
    REQUIRE(circles.size() == 2);
    CHECK(circles[0]["inclusion"] == false);
    CHECK(circles[0]["circle"]["radius"].get<double>() == Approx(300.0));
    CHECK(circles[1]["circle"]["center"][0].get<double>() == Approx(-10.49535).margin(1e-9));

    // Mistakes are caught before any planning.
    const Outcome bad = run_starling(
        "plan configs/scenarios/christmas-geo.yaml --export '" + (out / "m.gpx").string() + "'",
        folder);
    CHECK(bad.status == 1);
    CHECK_THAT(bad.err, Catch::Contains("m.gpx") && Catch::Contains(".waypoints"));
    CHECK_THAT(bad.out, !Catch::Contains("evaluations"));
    const Outcome frame = run_starling(
        "plan configs/scenarios/christmas-geo.yaml --altitude-frame agl --export m.kml", folder);
    CHECK(frame.status == 1);
    CHECK_THAT(frame.err, Catch::Contains("--altitude-frame") && Catch::Contains("terrain"));
    const Outcome nowhere = run_starling(
        "plan configs/scenarios/synthetic-1.yaml --export '" + (out / "n.kml").string() + "'",
        folder);
    CHECK(nowhere.status == 1);
    CHECK_THAT(nowhere.err, Catch::Contains("synthetic-1.yaml") && Catch::Contains("origin"));
}

TEST_CASE("every shipped scenario builds and every shipped experiment passes starling run --check",
          "[path_planning][commands]") {
    const bool have_dem = !testing::require_shared_file("data/ChrismasTerrain.tif").empty();
    testing::TemporaryFolder folder;
    std::size_t scenarios = 0, experiments = 0;
    for (const auto& entry :
         std::filesystem::directory_iterator(testing::source_path("configs/scenarios"))) {
        if (entry.path().extension() != ".yaml") continue;
        if (!have_dem && slurp(entry.path()).find("ChrismasTerrain") != std::string::npos) continue;
        INFO(entry.path().string());
        CHECK_NOTHROW(path_planning::make_uav_path_problem(entry.path()));
        ++scenarios;
    }
    for (const auto& entry :
         std::filesystem::directory_iterator(testing::source_path("configs/experiments"))) {
        if (entry.path().extension() != ".yaml") continue;
        const std::string text = slurp(entry.path());
        if (!have_dem && text.find("christmas") != std::string::npos) continue;
        // The CEC suites come from the pagmo plugin, which a build may leave out.
        if (text.find("name: cec20") != std::string::npos &&
            !std::filesystem::exists(std::filesystem::path(STARLING_BINARY_DIR) /
                                     "lib/starling/plugins/libstarling_pagmo.so"))
            continue;
        const Outcome o = run_starling("run '" + entry.path().string() + "' --check", folder);
        INFO(entry.path().string() << "\n" << o.out << o.err);
        CHECK(o.status == 0);
        CHECK_THAT(o.out, Catch::Contains("is valid"));
        ++experiments;
    }
    CHECK(scenarios >= (have_dem ? 18u : 8u));
    CHECK(experiments >= (have_dem ? 5u : 1u));
}

TEST_CASE("starling list shows the cost terms, and plan prints a scenario's added term",
          "[path_planning][commands][cost_terms]") {
    testing::TemporaryFolder folder;
    const Outcome listed = run_starling("list cost-terms", folder);
    INFO(listed.out << listed.err);
    REQUIRE(listed.status == 0);
    CHECK_THAT(listed.out, Catch::Contains("cost-terms:") && Catch::Contains("no-fly-zones") &&
                               Catch::Contains("smoothness") && Catch::Contains("margin"));
    const Outcome json = run_starling("list --json cost-terms", folder);
    REQUIRE(json.status == 0);
    const nlohmann::json j = nlohmann::json::parse(json.out);
    REQUIRE(j.contains("cost-terms"));
    CHECK(j["cost-terms"].size() >= 5);
    CHECK_FALSE(j.contains("algorithms"));

    // A scenario that weighs the paper's terms by name and adds a no-fly zone (a GeoJSON square
    // in WGS84 near the straight line of a placed flat terrain).
    folder.write("zone.geojson",
                 R"({"type": "FeatureCollection", "features": [{"type": "Feature",
                    "properties": {}, "geometry": {"type": "Polygon", "coordinates":
                    [[[151.2015, -33.8670], [151.2035, -33.8670], [151.2035, -33.8652],
                      [151.2015, -33.8652], [151.2015, -33.8670]]]}}]})");
    const auto scenario = folder.write(
        "zoned.yaml",
        "mode: safe\n"
        "terrain: {type: flat, height: 0, width: 2000, depth: 2000, resolution: 10, "
        "origin: {latitude: -33.87643, longitude: 151.191778}}\n"
        "start: [100, 1000, 150]\ngoal: [1900, 1000, 150]\nnodes: 5\n"
        "altitude: {min: 100, max: 200}\nthreats: []\n"
        "cost: {terms: [{name: no-fly-zones, file: zone.geojson}], weights: {length: 4}}\n");
    const Outcome planned = run_starling(
        "plan '" + scenario.string() + "' --set population=30 --set iterations=10", folder);
    INFO(planned.out << planned.err);
    REQUIRE((planned.status == 0 || planned.status == 3));
    CHECK_THAT(planned.out, Catch::Matches("[\\s\\S]*no-fly-zones +[0-9inf.]+[\\s\\S]*"));
    CHECK_THAT(planned.out, Catch::Matches("[\\s\\S]*F1 +length[\\s\\S]*"));
}
