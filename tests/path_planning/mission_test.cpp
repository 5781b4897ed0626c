// Mission files: each format's structure, positions and altitudes checked against the DEMs made
// here (read independently through OGR), the take-off and finish items, and the errors. The
// GeoJSON and KML files are also opened with GDAL/OGR, the library QGIS reads them with.

#include "mission_support.hpp"

#include "starling/core/error.hpp"
#include "starling/path_planning/mission/mission_files.hpp"

#include <gdal_priv.h>
#include <kml/dom.h>
#include <ogrsf_frmts.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

using namespace starling;
using namespace starling::path_planning;
using nlohmann::json;
using starling::testing::DemLocator;
using starling::testing::FixtureDem;

namespace {

// A planned path on a fixture DEM: the scenario, its model and a straight path through it.
struct Fixture {
    FixtureDem dem;
    std::array<double, 2> start{}, goal{};  // latitude, longitude as the scenario gives them
    std::shared_ptr<const PathModel> model;
    std::vector<double> decision;
    std::vector<PathPoint> path;
};

Fixture plan_on(const testing::TemporaryFolder& folder, const FixtureDem& dem,
                const std::string& mode = "safe") {
    Fixture f;
    f.dem = dem;
    const auto file = testing::write_fixture_dem(folder.path(), dem);
    const DemLocator locate(dem);
    f.start = locate.latitude_longitude_of(12.5, 85.5);
    f.goal = locate.latitude_longitude_of(95.5, 14.5);
    const auto threat = locate.latitude_longitude_of(20.5, 20.5);
    const auto scenario =
        folder.write(dem.name + "-" + mode + ".yaml",
                     testing::geographic_scenario(file, f.start, f.goal, threat, mode));
    const UavPathProblem problem = make_uav_path_problem(scenario);
    f.model = problem.shared_model();
    f.decision = testing::straight_decision(*f.model, 110.0);
    f.path = problem.path(f.decision);
    return f;
}

Mission mission_of(const Fixture& f, const MissionOptions& options = {}) {
    return build_mission(*f.model, f.path, options, 1234.5, true);
}

std::vector<std::vector<std::string>> waypoint_rows(const std::string& text, std::string& header) {
    std::istringstream in(text);
    std::getline(in, header);
    std::vector<std::vector<std::string>> rows;
    std::string line;
    while (std::getline(in, line)) {
        std::vector<std::string> fields;
        std::string field;
        std::istringstream cells(line);
        while (std::getline(cells, field, '\t'))
            fields.push_back(field);
        rows.push_back(fields);
    }
    return rows;
}

// Every heights above ground of the path, start to goal, as the scenario and decision give them.
std::vector<double> planned_agl(const Fixture& f) {
    std::vector<double> agl{f.model->start[2]};
    for (std::size_t i = 2; i < f.decision.size(); i += 3)
        agl.push_back(f.decision[i]);
    agl.push_back(f.model->goal[2]);
    return agl;
}

std::filesystem::path written(const testing::TemporaryFolder& folder, const Mission& m,
                              const std::string& name) {
    const auto file = folder.path() / name;
    write_mission(m, file);
    return file;
}

std::string slurp(const std::filesystem::path& file) {
    std::ifstream in(file);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

struct DatasetCloser {
    void operator()(GDALDataset* d) const { GDALClose(GDALDataset::ToHandle(d)); }
};

// Features per geometry type, as OGR reads the file.
std::map<std::string, int> ogr_geometry_counts(const std::filesystem::path& file) {
    GDALAllRegister();
    std::unique_ptr<GDALDataset, DatasetCloser> d(
        GDALDataset::Open(file.string().c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
    REQUIRE(d);
    std::map<std::string, int> counts;
    for (OGRLayer* layer : d->GetLayers())
        for (const auto& feature : *layer) {
            const OGRGeometry* g = feature->GetGeometryRef();
            REQUIRE(g != nullptr);
            std::string type = OGRGeometryTypeToName(g->getGeometryType());
            ++counts[type];
        }
    return counts;
}

}  // namespace

TEST_CASE(".waypoints is QGC WPL 110: home first, twelve tab-separated fields per item",
          "[path_planning][mission]") {
    testing::TemporaryFolder folder;
    const Fixture f = plan_on(folder, testing::projected_dem());
    MissionOptions options;
    options.takeoff_altitude = 30.0;
    options.finish = MissionFinish::land;
    const Mission m = mission_of(f, options);
    std::string header;
    const auto rows = waypoint_rows(slurp(written(folder, m, "m.waypoints")), header);
    CHECK(header == "QGC WPL 110");
    const std::size_t waypoints = f.model->nodes;
    REQUIRE(rows.size() == 1 + 1 + waypoints + 1);  // home, take-off, path, land
    for (std::size_t i = 0; i < rows.size(); ++i) {
        INFO("row " << i);
        REQUIRE(rows[i].size() == 12);
        CHECK(std::stoul(rows[i][0]) == i);
        CHECK(rows[i][1] == (i == 0 ? "1" : "0"));
        CHECK(rows[i][11] == "1");
    }
    // Home: frame 0 (AMSL), NAV_WAYPOINT, at the start on the ground.
    CHECK(rows[0][2] == "0");
    CHECK(rows[0][3] == "16");
    const DemLocator locate(f.dem);
    CHECK(std::stod(rows[0][8]) == Approx(f.start[0]).margin(1e-7));
    CHECK(std::stod(rows[0][9]) == Approx(f.start[1]).margin(1e-7));
    CHECK(std::stod(rows[0][10]) == Approx(locate.height_at(f.start[0], f.start[1])).margin(2e-3));
    CHECK(rows[1][3] == "22");
    CHECK(std::stod(rows[1][10]) == 30.0);
    for (std::size_t i = 2; i < rows.size() - 1; ++i) {
        CHECK(rows[i][3] == "16");
        CHECK(rows[i][2] == "3");  // relative to home by default
    }
    CHECK(rows.back()[3] == "21");
    // Latitude before longitude: the fixture lies at about 10.5 S, 105.6 E.
    CHECK(std::stod(rows[2][8]) == Approx(-10.5).margin(0.1));
    CHECK(std::stod(rows[2][9]) == Approx(105.6).margin(0.1));
}

TEST_CASE(".plan is QGroundControl's JSON plan with the documented keys and types",
          "[path_planning][mission]") {
    testing::TemporaryFolder folder;
    const Fixture f = plan_on(folder, testing::projected_dem());
    MissionOptions options;
    options.takeoff_altitude = 25.0;
    options.finish = MissionFinish::rtl;
    options.firmware = Firmware::px4;
    const json plan = json::parse(slurp(written(folder, mission_of(f, options), "m.plan")));
    CHECK(plan.at("fileType") == "Plan");
    CHECK(plan.at("version") == 1);
    CHECK(plan.at("groundStation").is_string());
    const json& mission = plan.at("mission");
    CHECK(mission.at("version") == 2);
    CHECK(mission.at("firmwareType") == 12);
    CHECK(mission.at("vehicleType") == 2);
    CHECK(mission.at("cruiseSpeed").is_number());
    CHECK(mission.at("hoverSpeed").is_number());
    const json& home = mission.at("plannedHomePosition");
    REQUIRE(home.is_array());
    REQUIRE(home.size() == 3);
    CHECK(home[0].get<double>() == Approx(f.start[0]).margin(1e-7));
    CHECK(home[1].get<double>() == Approx(f.start[1]).margin(1e-7));
    const json& items = mission.at("items");
    REQUIRE(items.is_array());
    REQUIRE(items.size() == 1 + f.model->nodes + 1);
    for (std::size_t i = 0; i < items.size(); ++i) {
        const json& item = items[i];
        INFO("item " << i);
        CHECK(item.at("type") == "SimpleItem");
        CHECK(item.at("autoContinue").is_boolean());
        CHECK(item.at("command").is_number_integer());
        CHECK(item.at("frame").is_number_integer());
        CHECK(item.at("doJumpId") == i + 1);
        REQUIRE(item.at("params").size() == 7);
        for (const json& p : item.at("params"))
            CHECK((p.is_number() || p.is_null()));
    }
    CHECK(items.front().at("command") == 22);
    CHECK(items[1].at("command") == 16);
    CHECK(items[1].at("params")[3].is_null());  // PX4: NaN yaw keeps the heading mode
    CHECK(items.back().at("command") == 20);
    // The fixture's one threat has a top, which the path may overfly: no fence circle for it.
    CHECK(plan.at("geoFence").at("circles").empty());
}

TEST_CASE(".geojson is a FeatureCollection of the path, home, waypoints and threats",
          "[path_planning][mission]") {
    testing::TemporaryFolder folder;
    const Fixture f = plan_on(folder, testing::geographic_dem());
    const Mission m = mission_of(f);
    const auto file = written(folder, m, "m.geojson");
    const json g = json::parse(slurp(file));
    CHECK(g.at("type") == "FeatureCollection");
    std::map<std::string, int> kinds;
    for (const json& feature : g.at("features")) {
        CHECK(feature.at("type") == "Feature");
        CHECK(feature.at("geometry").at("type").is_string());
        CHECK(feature.at("geometry").at("coordinates").is_array());
        CHECK(feature.at("properties").is_object());
        ++kinds[feature.at("properties").at("kind").get<std::string>()];
    }
    CHECK(kinds["path"] == 1);
    CHECK(kinds["home"] == 1);
    CHECK(kinds["waypoint"] == int(f.model->nodes));
    CHECK(kinds["threat"] == 1);
    const json& path = g.at("features")[0];
    REQUIRE(path.at("geometry").at("type") == "LineString");
    const json& line = path.at("geometry").at("coordinates");
    REQUIRE(line.size() == f.model->nodes);
    for (const json& p : line)
        CHECK(p.size() == 3);  // longitude, latitude, altitude
    CHECK(line.front()[0].get<double>() == Approx(f.start[1]).margin(1e-7));
    CHECK(line.front()[1].get<double>() == Approx(f.start[0]).margin(1e-7));
    CHECK(line.back()[0].get<double>() == Approx(f.goal[1]).margin(1e-7));
    CHECK(line.back()[1].get<double>() == Approx(f.goal[0]).margin(1e-7));
    const json& threat = g.at("features").back();
    CHECK(threat.at("geometry").at("type") == "Polygon");
    const json& ring = threat.at("geometry").at("coordinates")[0];
    CHECK(ring.front() == ring.back());
    CHECK(threat.at("properties").at("top_amsl").is_number());
    // OGR (QGIS's reader) sees the same features.
    const auto counts = ogr_geometry_counts(file);
    CHECK(counts.at("3D Line String") == 1);
    CHECK(counts.at("3D Point") == 1 + int(f.model->nodes));
    CHECK(counts.at("Polygon") == 1);
}

TEST_CASE(".kml is well-formed KML 2.2 with the path at absolute altitudes",
          "[path_planning][mission]") {
    testing::TemporaryFolder folder;
    const Fixture f = plan_on(folder, testing::projected_dem());
    const Mission m = mission_of(f);
    const auto file = written(folder, m, "m.kml");
    const std::string text = slurp(file);
    // Well-formed (libkml's expat parser), a <kml> root in the KML 2.2 namespace.
    std::string errors;
    const kmldom::ElementPtr parsed = kmldom::Parse(text, &errors);
    INFO(errors);
    REQUIRE(parsed);
    CHECK_THAT(text, Catch::StartsWith("<?xml version=\"1.0\" encoding=\"utf-8\"?>") &&
                         Catch::Contains("<kml xmlns=\"http://www.opengis.net/kml/2.2\">"));
    const kmldom::KmlPtr root = kmldom::AsKml(parsed);
    REQUIRE(root);
    const kmldom::DocumentPtr document = kmldom::AsDocument(root->get_feature());
    REQUIRE(document);
    // home, then the Path, Waypoints and Threats folders.
    REQUIRE(document->get_feature_array_size() == 4);
    const kmldom::FolderPtr path_folder = kmldom::AsFolder(document->get_feature_array_at(1));
    REQUIRE(path_folder);
    const kmldom::PlacemarkPtr path = kmldom::AsPlacemark(path_folder->get_feature_array_at(0));
    REQUIRE(path);
    const kmldom::LineStringPtr line = kmldom::AsLineString(path->get_geometry());
    REQUIRE(line);
    CHECK(line->get_altitudemode() == kmldom::ALTITUDEMODE_ABSOLUTE);
    const kmldom::CoordinatesPtr c = line->get_coordinates();
    REQUIRE(c->get_coordinates_array_size() == f.model->nodes);
    CHECK(c->get_coordinates_array_at(0).get_latitude() == Approx(f.start[0]).margin(1e-7));
    CHECK(c->get_coordinates_array_at(0).get_longitude() == Approx(f.start[1]).margin(1e-7));
    const auto last = c->get_coordinates_array_at(f.model->nodes - 1);
    CHECK(last.get_latitude() == Approx(f.goal[0]).margin(1e-7));
    CHECK(last.get_longitude() == Approx(f.goal[1]).margin(1e-7));
    CHECK(last.get_altitude() == Approx(m.waypoints.back().amsl).margin(1e-6));
    const kmldom::FolderPtr waypoints = kmldom::AsFolder(document->get_feature_array_at(2));
    REQUIRE(waypoints);
    CHECK(waypoints->get_feature_array_size() == f.model->nodes);
    // OGR reads it too.
    const auto counts = ogr_geometry_counts(file);
    int features = 0;
    for (const auto& [type, n] : counts)
        features += n;
    CHECK(features == 1 + 1 + int(f.model->nodes) + 1);
}

TEST_CASE(".csv has a row per waypoint with positions, altitudes and plane coordinates",
          "[path_planning][mission]") {
    testing::TemporaryFolder folder;
    const Fixture f = plan_on(folder, testing::projected_dem());
    const auto table = testing::read_csv(written(folder, mission_of(f), "m.csv"));
    CHECK(table.header == std::vector<std::string>{"waypoint", "latitude", "longitude", "agl_m",
                                                   "amsl_m", "relative_m", "ground_m", "x_m", "y_m",
                                                   "leg_clearance_m"});
    REQUIRE(table.rows.size() == f.model->nodes);
    CHECK(table.text(0, "waypoint") == "start");
    CHECK(table.text(table.rows.size() - 1, "waypoint") == "goal");
    CHECK(table.number(0, "latitude") == Approx(f.start[0]).margin(1e-7));
    CHECK(table.number(0, "longitude") == Approx(f.start[1]).margin(1e-7));
    CHECK(table.number(0, "x_m") == Approx(f.model->start[0]).margin(1e-5));
    const std::size_t g = table.rows.size() - 1;
    CHECK(table.number(g, "latitude") == Approx(f.goal[0]).margin(1e-7));
    CHECK(table.number(g, "longitude") == Approx(f.goal[1]).margin(1e-7));
    CHECK(table.number(g, "agl_m") == Approx(140.0));
}

TEST_CASE("altitudes in the three frames agree with the DEM's heights at each waypoint",
          "[path_planning][mission]") {
    testing::TemporaryFolder folder;
    const std::string dem_name = GENERATE(std::string("projected"), std::string("geographic"));
    const std::string mode = GENERATE(std::string("safe"), std::string("reference"));
    const FixtureDem dem =
        dem_name == "projected" ? testing::projected_dem() : testing::geographic_dem();
    const Fixture f = plan_on(folder, dem, mode);
    const DemLocator locate(dem);
    // The ground as each mode reads the DEM: bilinear between pixel centres (safe; the
    // geographic DEM through its warp to metres), the nearest pixel (reference).
    const auto ground = [&](double latitude, double longitude) {
        if (mode == "safe") return locate.height_at(latitude, longitude);
        const auto p = locate.pixel_of(latitude, longitude);
        return dem.heights(std::floor(p[0]), std::floor(p[1]));
    };
    const double tolerance = dem_name == "geographic" && mode == "safe" ? 0.02 : 2e-3;
    const std::vector<double> agl = planned_agl(f);
    const double home = ground(f.start[0], f.start[1]);
    for (const AltitudeFrame frame :
         {AltitudeFrame::relative, AltitudeFrame::terrain, AltitudeFrame::amsl}) {
        INFO(dem_name << " DEM, " << mode << " mode, " << to_string(frame) << " frame");
        MissionOptions options;
        options.altitude_frame = frame;
        std::string header;
        const auto rows = waypoint_rows(
            slurp(written(folder, mission_of(f, options), "a-" + to_string(frame) + ".waypoints")),
            header);
        REQUIRE(rows.size() == 1 + agl.size());
        CHECK(std::stod(rows[0][10]) == Approx(home).margin(tolerance));
        const std::string mav_frame = frame == AltitudeFrame::relative  ? "3"
                                      : frame == AltitudeFrame::terrain ? "10"
                                                                        : "0";
        for (std::size_t i = 0; i < agl.size(); ++i) {
            const auto& row = rows[i + 1];
            CHECK(row[2] == mav_frame);
            const double latitude = std::stod(row[8]), longitude = std::stod(row[9]);
            const double altitude = std::stod(row[10]);
            const double amsl = ground(latitude, longitude) + agl[i];
            const double expected = frame == AltitudeFrame::relative  ? amsl - home
                                    : frame == AltitudeFrame::terrain ? agl[i]
                                                                      : amsl;
            CHECK(altitude == Approx(expected).margin(tolerance));
        }
    }
}

TEST_CASE("take-off and finish items follow the options in every altitude frame",
          "[path_planning][mission]") {
    testing::TemporaryFolder folder;
    const Fixture f = plan_on(folder, testing::projected_dem());
    MissionOptions options;
    options.takeoff_altitude = 40.0;
    options.finish = MissionFinish::land;
    options.altitude_frame = AltitudeFrame::amsl;
    const Mission m = mission_of(f, options);
    REQUIRE(m.items.size() == f.model->nodes + 2);
    CHECK(m.items.front().command == mavlink::nav_takeoff);
    CHECK(m.items.front().altitude == Approx(m.home_amsl + 40.0));
    CHECK(m.items.back().command == mavlink::nav_land);
    CHECK(m.items.back().latitude == Approx(f.goal[0]).margin(1e-9));
    CHECK(m.items.back().altitude == Approx(m.waypoints.back().ground));  // AMSL ground

    options.takeoff_altitude.reset();
    options.finish = MissionFinish::none;
    const Mission plain = mission_of(f, options);
    REQUIRE(plain.items.size() == f.model->nodes);
    CHECK(plain.items.front().command == mavlink::nav_waypoint);
    CHECK(plain.items.back().command == mavlink::nav_waypoint);

    options.vehicle = VehicleType::plane;
    options.takeoff_altitude = 50.0;
    const json plan = json::parse(qgc_plan_text(mission_of(f, options)));
    CHECK(plan["mission"]["vehicleType"] == 1);
    CHECK(plan["mission"]["items"][0]["params"][0] == 15.0);  // planes need a take-off pitch

    options.takeoff_altitude = -5.0;
    CHECK_THROWS_WITH(mission_of(f, options),
                      Catch::Contains("--takeoff") && Catch::Contains("> 0"));
}

TEST_CASE("a path point on top of the one before it is one waypoint", "[path_planning][mission]") {
    testing::TemporaryFolder folder;
    Fixture f = plan_on(folder, testing::projected_dem());
    // Points 1 and 2 of the path on top of the start, as optimizers leave them.
    std::vector<PathPoint> path = f.path;
    path[1] = path[0];
    path[2] = path[0];
    const Mission m = build_mission(*f.model, path, {}, 0.0, true);
    REQUIRE(m.waypoints.size() == path.size() - 2);
    CHECK(m.waypoints[0].name == "start");
    CHECK(m.waypoints[1].name == "3");  // the names keep the path's numbering
    CHECK(m.waypoints.back().name == "goal");
}

TEST_CASE("mission files: unknown formats and unwritable places are errors naming the file",
          "[path_planning][mission]") {
    testing::TemporaryFolder folder;
    const Fixture f = plan_on(folder, testing::projected_dem());
    const Mission m = mission_of(f);
    CHECK_THROWS_WITH(
        write_mission(m, folder.path() / "m.gpx"),
        Catch::Contains("m.gpx") && Catch::Contains(".waypoints") && Catch::Contains(".geojson"));
    const auto blocker = folder.write("a-file", "x");
    CHECK_THROWS_WITH(write_mission(m, blocker / "m.kml"), Catch::Contains("m.kml"));
    CHECK(mission_format_of("M.WAYPOINTS") == MissionFormat::waypoints);
    // A terrain with no place on Earth gives no mission.
    const auto nowhere = folder.write("nowhere.yaml",
                                      "terrain: {type: flat, width: 1000, depth: 1000}\n"
                                      "start: [100, 100, 120]\ngoal: [900, 900, 120]\n");
    const UavPathProblem p = make_uav_path_problem(nowhere);
    const std::vector<double> x = testing::straight_decision(p.model(), 120.0);
    CHECK_THROWS_WITH(build_mission(p.model(), p.path(x), {}, 0.0, true),
                      Catch::Contains("no place on Earth"));
}

TEST_CASE("each leg's least clearance over the terrain is found between the waypoints",
          "[path_planning][mission]") {
    testing::TemporaryFolder folder;
    // Flat ground at 20 m with a ridge 80 m higher along raster column 60.
    FixtureDem dem = testing::projected_dem();
    const auto file = testing::write_geotiff(folder.path() / "ridge.tif", dem.spec,
                                             [](int c, int) { return c == 60 ? 100.0 : 20.0; });
    const auto scenario = folder.write(
        "ridge.yaml", "terrain: {type: dem, file: '" + file.string() +
                          "'}\nstart: [100, 500, 120]\ngoal: [1100, 400, 120]\nnodes: 3\n"
                          "altitude: {min: 100, max: 200}\n");
    const UavPathProblem p = make_uav_path_problem(scenario);
    // One waypoint west of the ridge, 120 m up: the leg to the goal crosses the ridge's top.
    const std::vector<double> x{400.0, 450.0, 120.0};
    const Mission m = build_mission(p.model(), p.path(x), {}, 0.0, true);
    REQUIRE(m.waypoints.size() == 3);
    REQUIRE(m.waypoints[0].leg_clearance);
    CHECK(*m.waypoints[0].leg_clearance == Approx(120.0));
    REQUIRE(m.waypoints[1].leg_clearance);
    // 120 m over the ridge's 80 m at best 40 m; sampling every half pixel finds within 20 m of it.
    CHECK(*m.waypoints[1].leg_clearance < 60.0);
    CHECK(*m.waypoints[1].leg_clearance >= 40.0 - 1e-9);
    CHECK_FALSE(m.waypoints[2].leg_clearance);
    CHECK(m.lowest_leg() == 1);
    const auto table = testing::read_csv(written(folder, m, "ridge.csv"));
    CHECK(table.number(1, "leg_clearance_m") == Approx(*m.waypoints[1].leg_clearance).margin(1e-3));
}
