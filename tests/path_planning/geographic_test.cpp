// Latitude/longitude in and out: the frames between the modes' planes and WGS84, scenarios given
// in degrees, and their errors. DEMs made here: one projected, one geographic.

#include "mission_support.hpp"

#include "starling/core/error.hpp"
#include "starling/path_planning/scenario/scenario.hpp"
#include "starling/path_planning/terrain/geographic_frame.hpp"

using namespace starling;
using namespace starling::path_planning;
using starling::testing::DemLocator;
using starling::testing::FixtureDem;

namespace {

FixtureDem dem_of(const std::string& name) {
    return name == "projected" ? testing::projected_dem() : testing::geographic_dem();
}

}  // namespace

TEST_CASE("map -> latitude/longitude -> map comes back within 1 cm on both DEMs and modes",
          "[path_planning][geographic]") {
    testing::TemporaryFolder folder;
    const std::string name = GENERATE(std::string("projected"), std::string("geographic"));
    const CostMode mode = GENERATE(CostMode::safe, CostMode::reference);
    const FixtureDem dem = dem_of(name);
    const auto file = testing::write_fixture_dem(folder.path(), dem);
    const auto terrain =
        load_dem(file, {mode == CostMode::reference ? DemGrid::reference : DemGrid::metric, 0.0});
    const GeographicFrame frame(*terrain, mode);
    INFO(name << ", " << to_string(mode) << " mode");
    // Metres per plane unit: the map in metres; pixels of 10 m, or about 11 m for 0.0001 deg.
    const double unit_metres = mode == CostMode::safe ? 1.0 : name == "projected" ? 10.0 : 11.0;
    const double x_max = mode == CostMode::safe ? terrain->width() : double(terrain->columns());
    const double y_max = mode == CostMode::safe ? terrain->depth() : double(terrain->rows());
    for (int i = 0; i <= 10; ++i)
        for (int j = 0; j <= 10; ++j) {
            const double x = x_max * i / 10.0, y = y_max * j / 10.0;
            const GeographicPoint g = frame.to_geographic(x, y);
            const auto back = frame.to_plane(g);
            CHECK(std::hypot(back[0] - x, back[1] - y) * unit_metres < 0.01);
        }
}

TEST_CASE("the frames place pixels and map points where OGR says the DEM has them",
          "[path_planning][geographic]") {
    testing::TemporaryFolder folder;
    const std::string name = GENERATE(std::string("projected"), std::string("geographic"));
    const FixtureDem dem = dem_of(name);
    const auto file = testing::write_fixture_dem(folder.path(), dem);
    const DemLocator locate(dem);
    INFO(name);
    // Reference mode: 1-based pixel (c, r) is the centre of raster pixel (c - 1, r - 1).
    const auto stored = load_dem(file, {DemGrid::reference, 0.0});
    const GeographicFrame pixels(*stored, CostMode::reference);
    for (const auto& [c, r] : {std::pair{1.0, 1.0}, {37.0, 52.0}, {100.0, 100.0}}) {
        const GeographicPoint g = pixels.to_geographic(c, r);
        const auto expected = locate.latitude_longitude_of(c - 0.5, r - 0.5);
        CHECK(g.latitude == Approx(expected[0]).margin(1e-9));
        CHECK(g.longitude == Approx(expected[1]).margin(1e-9));
    }
    // Safe mode: the map point under a latitude/longitude has the DEM's height there.
    const auto metric = load_dem(file);
    const GeographicFrame map(*metric, CostMode::safe);
    for (const auto& [c, r] : {std::pair{10.3, 20.7}, {55.0, 44.5}, {90.2, 80.9}}) {
        const auto ll = locate.latitude_longitude_of(c, r);
        const auto xy = map.to_plane({ll[0], ll[1]});
        CHECK(metric->height_at(xy[0], xy[1]) ==
              Approx(locate.height_at(ll[0], ll[1])).margin(0.01));
    }
}

TEST_CASE("a scenario in latitude/longitude resolves to the same model as one in metres",
          "[path_planning][geographic]") {
    testing::TemporaryFolder folder;
    const FixtureDem dem = testing::projected_dem();
    const auto file = testing::write_fixture_dem(folder.path(), dem);
    const DemLocator locate(dem);
    // Pixel positions (fractional, corner origin) and their map-frame metres: the map's (0, 0)
    // is the centre of the south-west pixel, 10 m pixels, 100 rows.
    const auto map_of = [](double c, double r) {
        return std::array{(c - 0.5) * 10.0, (100.0 - 0.5 - r) * 10.0};
    };
    const auto start = locate.latitude_longitude_of(10.5, 90.5);
    const auto goal = locate.latitude_longitude_of(110.5, 15.5);
    const auto threat = locate.latitude_longitude_of(60.5, 20.5);
    const auto scenario_file =
        folder.write("geo.yaml", testing::geographic_scenario(file, start, goal, threat));
    const UavPathProblem safe = make_uav_path_problem(scenario_file);
    const PathModel& m = safe.model();
    CHECK(m.start[0] == Approx(map_of(10.5, 90.5)[0]).margin(1e-4));
    CHECK(m.start[1] == Approx(map_of(10.5, 90.5)[1]).margin(1e-4));
    CHECK(m.start[2] == 120.0);
    CHECK(m.goal[0] == Approx(map_of(110.5, 15.5)[0]).margin(1e-4));
    CHECK(m.goal[1] == Approx(map_of(110.5, 15.5)[1]).margin(1e-4));
    REQUIRE(m.threats.size() == 1);
    CHECK(m.threats[0].x == Approx(map_of(60.5, 20.5)[0]).margin(1e-4));
    CHECK(m.threats[0].radius == 40.0);
    REQUIRE(m.threats[0].top);
    CHECK(*m.threats[0].top == Approx(dem.heights(60.0, 20.0) + 60.0).margin(1e-3));

    // Reference mode on the same file: 1-based pixels.
    const UavPathProblem reference = make_uav_path_problem(scenario_file, CostMode::reference);
    CHECK(reference.model().start[0] == Approx(11.0).margin(1e-6));
    CHECK(reference.model().start[1] == Approx(91.0).margin(1e-6));
}

TEST_CASE("geographic input works on a geographic DEM and on flat terrain given an origin",
          "[path_planning][geographic]") {
    testing::TemporaryFolder folder;
    SECTION("geographic DEM, safe and reference mode") {
        const FixtureDem dem = testing::geographic_dem();
        const auto file = testing::write_fixture_dem(folder.path(), dem);
        const DemLocator locate(dem);
        const auto start = locate.latitude_longitude_of(15.0, 80.0);
        const auto goal = locate.latitude_longitude_of(95.0, 20.0);
        const auto threat = locate.latitude_longitude_of(20.0, 20.0);
        for (const std::string mode : {"safe", "reference"}) {
            INFO(mode);
            const auto scenario_file = folder.write(
                mode + ".yaml", testing::geographic_scenario(file, start, goal, threat, mode));
            const UavPathProblem p = make_uav_path_problem(scenario_file);
            const PathModel& m = p.model();
            const GeographicFrame frame(*m.terrain, m.mode);
            const GeographicPoint back = frame.to_geographic(m.start[0], m.start[1]);
            CHECK(back.latitude == Approx(start[0]).margin(1e-9));
            CHECK(back.longitude == Approx(start[1]).margin(1e-9));
            if (mode == "reference") {
                CHECK(m.start[0] == Approx(15.5).margin(1e-6));  // fractional pixel position + 0.5
                CHECK(m.start[1] == Approx(80.5).margin(1e-6));
            }
        }
    }
    SECTION("flat terrain placed on Earth by its origin") {
        const auto scenario_file = folder.write(
            "flat.yaml",
            "terrain: {type: flat, height: 12, width: 3000, depth: 2000, resolution: 10, "
            "origin: {latitude: 45.0, longitude: 7.0}}\n"
            "start: {latitude: 45.001, longitude: 7.001, height: 120}\n"
            "goal: {latitude: 45.015, longitude: 7.03, height: 120}\n"
            "threats: [{latitude: 45.008, longitude: 7.015, radius: 100}]\n");
        const UavPathProblem p = make_uav_path_problem(scenario_file);
        const PathModel& m = p.model();
        // 0.001 degree of latitude is 111.1 m; of longitude at 45 degrees, 78.8 m.
        CHECK(m.start[0] == Approx(78.8).epsilon(0.01));
        CHECK(m.start[1] == Approx(111.1).epsilon(0.01));
        CHECK(m.goal[0] == Approx(30 * 78.8).epsilon(0.01));
    }
}

TEST_CASE("geographic input mistakes are errors naming the file, the key and the point",
          "[path_planning][geographic]") {
    testing::TemporaryFolder folder;
    const FixtureDem dem = testing::projected_dem();
    const auto file = testing::write_fixture_dem(folder.path(), dem);
    const DemLocator locate(dem);
    const auto inside = locate.latitude_longitude_of(10.5, 90.5);
    const auto goal = locate.latitude_longitude_of(110.5, 15.5);
    const auto threat = locate.latitude_longitude_of(60.5, 20.5);
    const auto error_of = [](const std::filesystem::path& f) {
        try {
            make_uav_path_problem(f);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    SECTION("a start outside the DEM") {
        const std::array<double, 2> far{inside[0] + 0.05, inside[1]};  // 5.5 km north
        const auto f =
            folder.write("off.yaml", testing::geographic_scenario(file, far, goal, threat));
        const std::string e = error_of(f);
        CHECK_THAT(e, Catch::Contains("off.yaml") && Catch::Contains("'start'") &&
                          Catch::Contains("latitude") && Catch::Contains("off the DEM"));
    }
    SECTION("a latitude that lost its sign puts a threat far off the DEM") {
        const std::array<double, 2> lost_sign{-threat[0], threat[1]};  // north, not south
        const auto f =
            folder.write("sign.yaml", testing::geographic_scenario(file, inside, goal, lost_sign));
        CHECK_THAT(error_of(f),
                   Catch::Contains("'threats[0]'") && Catch::Contains("outside the DEM"));
    }
    SECTION("a latitude out of range") {
        const auto f = folder.write("range.yaml",
                                    "terrain: {type: dem, file: '" + file.string() +
                                        "'}\nstart: {latitude: 95, longitude: 105, height: 100}\n"
                                        "goal: [100, 100, 100]\n");
        CHECK_THAT(error_of(f), Catch::Contains("'start.latitude'") && Catch::Contains("<= 90"));
    }
    SECTION("a longitude without its latitude") {
        const auto f = folder.write("half.yaml", "terrain: {type: dem, file: '" + file.string() +
                                                     "'}\nstart: {longitude: 105, height: 100}\n"
                                                     "goal: [100, 100, 100]\n");
        CHECK_THAT(error_of(f), Catch::Contains("'start'") && Catch::Contains("both"));
    }
    SECTION("degrees on a terrain with no place on Earth") {
        const auto f = folder.write(
            "nowhere.yaml",
            "terrain: {type: synthetic, seed: 2, width: 2000, depth: 2000}\n"
            "start: {latitude: -10.5, longitude: 105.6, height: 150}\ngoal: [1500, 1500, 150]\n");
        CHECK_THAT(error_of(f), Catch::Contains("'start'") &&
                                    Catch::Contains("no place on Earth") &&
                                    Catch::Contains("origin"));
    }
    SECTION("x with latitude") {
        const auto f =
            folder.write("mixed.yaml", "terrain: {type: dem, file: '" + file.string() +
                                           "'}\nstart: {latitude: -10.5, longitude: 105.6, x: 3, "
                                           "height: 100}\ngoal: [100, 100, 100]\n");
        CHECK_THAT(error_of(f), Catch::Contains("'start.x'") && Catch::Contains("unknown key"));
    }
}
