// The mission writers, checked by reading their output back: a Mission made from the bytes (its
// names and description any text, as a scenario's may be; positions, altitudes, threats and
// items in the ranges build_mission produces) is written in every format; each output must
// parse (JSON, KML, tab- and comma-separated text) and give back the items' positions.

#include "fuzz_support.hpp"

#include "starling/path_planning/mission/mission_files.hpp"

#include <kml/dom.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <vector>

namespace {

using namespace starling;
using namespace starling::path_planning;

Mission mission_from(fuzz::Bytes& in) {
    Mission m;
    m.name = in.text(24);
    m.description = in.text(24);
    m.scenario_file = in.text(16);
    m.mode = in.byte() % 2 ? "safe" : "reference";
    m.plane_unit = m.mode == "safe" ? "m" : "px";
    m.cost = in.in(0.0, 1e6);
    m.feasible = in.byte() % 2;
    m.options.altitude_frame = AltitudeFrame(in.byte() % 3);
    if (in.byte() % 2) m.options.takeoff_altitude = in.in(1.0, 500.0);
    m.options.finish = MissionFinish(in.byte() % 3);
    m.options.vehicle = VehicleType(in.byte() % 2);
    m.options.firmware = Firmware(in.byte() % 2);
    m.options.cruise_speed = in.in(0.1, 100.0);
    m.options.hover_speed = in.in(0.1, 30.0);
    m.home = {in.in(-89.0, 89.0), in.in(-180.0, 180.0)};
    m.home_amsl = in.in(-400.0, 9000.0);
    const std::size_t n = 2 + in.byte() % 12;
    for (std::size_t i = 0; i < n; ++i) {
        MissionWaypoint w;
        w.name = i == 0 ? "start" : i + 1 == n ? "goal" : std::to_string(i);
        w.position = {in.in(-89.0, 89.0), in.in(-180.0, 180.0)};
        w.x = in.in(0.0, 1e5);
        w.y = in.in(0.0, 1e5);
        w.ground = in.in(-400.0, 8900.0);
        w.agl = in.in(0.0, 1000.0);
        w.amsl = w.ground + w.agl;
        w.relative = w.amsl - m.home_amsl;
        if (i + 1 < n) w.leg_clearance = in.in(-100.0, 1000.0);
        m.waypoints.push_back(w);
    }
    const std::size_t threats = in.byte() % 4;
    for (std::size_t i = 0; i < threats; ++i) {
        MissionThreat t;
        t.centre = {in.in(-89.0, 89.0), in.in(-180.0, 180.0)};
        t.radius = in.in(0.1, 5000.0);
        if (in.byte() % 2) t.radius_metres = t.radius;
        if (in.byte() % 2) t.top_amsl = in.in(-400.0, 9000.0);
        for (int k = 0; k <= 8; ++k) {
            const double a = 2.0 * M_PI * k / 8.0;
            t.outline.push_back(
                {t.centre.latitude + 0.01 * std::sin(a), t.centre.longitude + 0.01 * std::cos(a)});
        }
        t.outline.back() = t.outline.front();
        m.threats.push_back(t);
    }
    const auto nan = std::numeric_limits<double>::quiet_NaN();
    const std::uint8_t frame = mavlink::frame_of(m.options.altitude_frame);
    if (m.options.takeoff_altitude)
        m.items.push_back({mavlink::nav_takeoff,
                           frame,
                           {0, 0, 0, nan},
                           m.home.latitude,
                           m.home.longitude,
                           *m.options.takeoff_altitude});
    for (const MissionWaypoint& w : m.waypoints)
        m.items.push_back({mavlink::nav_waypoint,
                           frame,
                           {0, 0, 0, nan},
                           w.position.latitude,
                           w.position.longitude,
                           m.altitude_in_frame(w)});
    if (m.options.finish == MissionFinish::land)
        m.items.push_back({mavlink::nav_land,
                           frame,
                           {0, 0, 0, nan},
                           m.waypoints.back().position.latitude,
                           m.waypoints.back().position.longitude,
                           0.0});
    else if (m.options.finish == MissionFinish::rtl)
        m.items.push_back({mavlink::nav_return_to_launch, frame, {0, 0, 0, 0}, 0, 0, 0});
    return m;
}

std::vector<std::string> split(const std::string& line, char by) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    std::string f;
    while (std::getline(s, f, by))
        fields.push_back(f);
    if (!line.empty() && line.back() == by) fields.emplace_back();
    return fields;
}

bool near(double a, double b, double tolerance) {
    return std::abs(a - b) <= tolerance;
}

void check_waypoints(const Mission& m) {
    std::stringstream text(waypoints_text(m));
    std::string line;
    STARLING_FUZZ_CHECK(std::getline(text, line) && line == "QGC WPL 110");
    std::size_t count = 0;
    while (std::getline(text, line)) {
        const auto f = split(line, '\t');
        STARLING_FUZZ_CHECK(f.size() == 12);
        STARLING_FUZZ_CHECK(std::stoul(f[0]) == count);
        if (count > 0) {
            const MissionItem& item = m.items[count - 1];
            STARLING_FUZZ_CHECK(std::stoul(f[3]) == item.command);
            STARLING_FUZZ_CHECK(near(std::stod(f[8]), item.latitude, 1e-8));
            STARLING_FUZZ_CHECK(near(std::stod(f[9]), item.longitude, 1e-8));
            STARLING_FUZZ_CHECK(near(std::stod(f[10]), item.altitude, 1e-3));
        }
        ++count;
    }
    STARLING_FUZZ_CHECK(count == m.items.size() + 1);
}

void check_plan(const Mission& m) {
    const nlohmann::json plan = nlohmann::json::parse(qgc_plan_text(m));
    const auto& items = plan.at("mission").at("items");
    STARLING_FUZZ_CHECK(items.size() == m.items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
        STARLING_FUZZ_CHECK(items[i].at("command") == m.items[i].command);
        const auto& p = items[i].at("params");
        STARLING_FUZZ_CHECK(p.size() == 7);
        if (m.items[i].command != mavlink::nav_return_to_launch) {
            STARLING_FUZZ_CHECK(near(p[4].get<double>(), m.items[i].latitude, 1e-9));
            STARLING_FUZZ_CHECK(near(p[5].get<double>(), m.items[i].longitude, 1e-9));
        }
    }
}

void check_geojson(const Mission& m) {
    const nlohmann::json g = nlohmann::json::parse(geojson_text(m));
    STARLING_FUZZ_CHECK(g.at("type") == "FeatureCollection");
    std::size_t waypoints = 0;
    for (const auto& f : g.at("features")) {
        STARLING_FUZZ_CHECK(f.at("type") == "Feature");
        if (f.at("properties").value("kind", "") == "waypoint") ++waypoints;
    }
    STARLING_FUZZ_CHECK(waypoints == m.waypoints.size());
}

void check_kml(const Mission& m) {
    std::string errors;
    const std::string text = kml_text(m);
    const kmldom::ElementPtr root = kmldom::Parse(text, &errors);
    if (!root) std::fprintf(stderr, "libkml: %s\n", errors.c_str());
    STARLING_FUZZ_CHECK(root != nullptr);
    STARLING_FUZZ_CHECK(kmldom::AsKml(root) != nullptr);
}

void check_csv(const Mission& m) {
    std::stringstream text(mission_csv_text(m));
    std::string line;
    STARLING_FUZZ_CHECK(std::getline(text, line));
    const std::size_t columns = split(line, ',').size();
    std::size_t rows = 0;
    while (std::getline(text, line)) {
        const auto f = split(line, ',');
        STARLING_FUZZ_CHECK(f.size() == columns);
        STARLING_FUZZ_CHECK(f[0] == m.waypoints[rows].name);
        STARLING_FUZZ_CHECK(near(std::stod(f[1]), m.waypoints[rows].position.latitude, 1e-9));
        ++rows;
    }
    STARLING_FUZZ_CHECK(rows == m.waypoints.size());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzz::Bytes in(data, size);
    const Mission m = mission_from(in);
    fuzz::refusals_only([&] {
        check_waypoints(m);
        check_plan(m);
        check_geojson(m);
        check_kml(m);
        check_csv(m);
    });
    return 0;
}
