// GeoJSON (RFC 7946) for QGIS and other GIS: WGS84 longitude, latitude and altitude AMSL. One
// FeatureCollection: the path as a 3D LineString, home and every waypoint as 3D Points, every
// threat as its outline Polygon (counter-clockwise); each feature's properties say what it is
// ("kind") and carry its numbers.

#include "starling/path_planning/mission/mission_files.hpp"

#include <nlohmann/json.hpp>

namespace starling::path_planning {

namespace {

using nlohmann::json;

json position(const GeographicPoint& p, double altitude) {
    return json::array({p.longitude, p.latitude, altitude});
}

json feature(json geometry, json properties) {
    return {{"type", "Feature"},
            {"geometry", std::move(geometry)},
            {"properties", std::move(properties)}};
}

json optional_number(const std::optional<double>& v) {
    return v ? json(*v) : json(nullptr);
}

}  // namespace

// Long but flat: one block per kind of feature (path, home, waypoints, threats).
std::string geojson_text(const Mission& mission) {
    json features = json::array();

    json line = json::array();
    for (const MissionWaypoint& w : mission.waypoints)
        line.push_back(position(w.position, w.amsl));
    features.push_back(feature({{"type", "LineString"}, {"coordinates", line}},
                               {{"kind", "path"},
                                {"name", mission.name},
                                {"scenario", mission.scenario_file},
                                {"mode", mission.mode},
                                {"cost", mission.cost},
                                {"feasible", mission.feasible},
                                {"waypoints", mission.waypoints.size()},
                                {"altitude", "metres above mean sea level"}}));

    features.push_back(
        feature({{"type", "Point"}, {"coordinates", position(mission.home, mission.home_amsl)}},
                {{"kind", "home"}, {"name", "home"}, {"amsl", mission.home_amsl}}));

    for (std::size_t i = 0; i < mission.waypoints.size(); ++i) {
        const MissionWaypoint& w = mission.waypoints[i];
        features.push_back(
            feature({{"type", "Point"}, {"coordinates", position(w.position, w.amsl)}},
                    {{"kind", "waypoint"},
                     {"index", i},
                     {"name", w.name},
                     {"latitude", w.position.latitude},
                     {"longitude", w.position.longitude},
                     {"agl", w.agl},
                     {"amsl", w.amsl},
                     {"relative", w.relative},
                     {"ground", w.ground},
                     {"x", w.x},
                     {"y", w.y},
                     {"plane_unit", mission.plane_unit},
                     {"leg_clearance", optional_number(w.leg_clearance)}}));
    }

    for (std::size_t i = 0; i < mission.threats.size(); ++i) {
        const MissionThreat& t = mission.threats[i];
        json ring = json::array();
        for (const GeographicPoint& p : t.outline)
            ring.push_back(json::array({p.longitude, p.latitude}));
        features.push_back(feature({{"type", "Polygon"}, {"coordinates", json::array({ring})}},
                                   {{"kind", "threat"},
                                    {"index", i},
                                    {"name", "threat " + std::to_string(i + 1)},
                                    {"centre_latitude", t.centre.latitude},
                                    {"centre_longitude", t.centre.longitude},
                                    {"radius", t.radius},
                                    {"radius_unit", mission.plane_unit},
                                    {"radius_m", optional_number(t.radius_metres)},
                                    {"top_amsl", optional_number(t.top_amsl)}}));
    }

    const json collection = {
        {"type", "FeatureCollection"}, {"name", mission.name}, {"features", features}};
    // A scenario's name or path may hold bytes that are not UTF-8: replaced by U+FFFD, never an
    // exception (found by fuzzing: fuzz/regressions/mission_writers/).
    return collection.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace starling::path_planning
