#include "starling/path_planning/mission/mission.hpp"

#include "starling/core/error.hpp"
#include "starling/path_planning/terrain/geographic_frame.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace starling::path_planning {

namespace {

template <class Enum, std::size_t N>
Enum parse_name(const std::string& text, const std::string& option,
                const std::array<Enum, N>& values) {
    std::string names;
    for (Enum v : values) {
        if (to_string(v) == text) return v;
        names += (names.empty() ? "" : ", ") + to_string(v);
    }
    throw Error(fmt::format("{} '{}': expected one of: {}", option, text, names));
}

// Outline points per threat: a 5 degree step keeps the polygon within 0.1 % of the circle.
constexpr std::size_t outline_points = 72;
// Path points closer than this (metres, horizontally and vertically) are one waypoint.
constexpr double duplicate_tolerance = 0.01;

// The least height above the terrain along the straight 3D segment a-b, sampled every half
// pixel, with the mode's own terrain lookup.
double leg_clearance(const PathModel& model, const MissionWaypoint& a, const MissionWaypoint& b) {
    const Terrain& t = *model.terrain;
    const double step =
        model.mode == CostMode::reference ? 0.5 : 0.5 * std::min(t.spacing_x(), t.spacing_y());
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    const auto samples = std::size_t(std::ceil(length / step)) + 1;
    double lowest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k <= samples; ++k) {
        const double u = double(k) / double(samples);
        const auto ground = model.ground(a.x + u * (b.x - a.x), a.y + u * (b.y - a.y));
        if (!ground) continue;  // the plane's own limits keep legs on the map
        lowest = std::min(lowest, a.amsl + u * (b.amsl - a.amsl) - *ground);
    }
    return lowest;
}

// The terrain height under (x, y) of the plan's plane; an error naming `what` when it is off
// the terrain.
double ground_at(const PathModel& model, double x, double y, const std::string& what) {
    const auto g = model.ground(x, y);
    if (!g)
        throw Error(fmt::format("{} ({}, {} {}) is off the terrain", what, x, y, model.xy_unit()));
    return *g;
}

// Metres per unit of the plan's plane when it is metric: reference mode's pixels are metres
// times the pixel size when the grid is.
std::optional<double> metres_per_plane_unit(const PathModel& model) {
    const Terrain& terrain = *model.terrain;
    return model.mode == CostMode::safe ? std::optional<double>(1.0)
           : terrain.metric() &&
                   std::abs(terrain.spacing_x() - terrain.spacing_y()) <= 1e-9 * terrain.spacing_x()
               ? std::optional<double>(terrain.spacing_x())
               : std::nullopt;
}

// The path's points as waypoints, their heights above the ground, sea level and home. A path
// point on top of the one before (a zero-length segment, which optimizers often leave) would be
// a waypoint the vehicle is already at: it is left out of the mission, and the names keep the
// path's numbering.
std::vector<MissionWaypoint> mission_waypoints(const PathModel& model, const GeographicFrame& frame,
                                               const std::vector<PathPoint>& path,
                                               std::optional<double> metres_per_unit,
                                               double home_amsl) {
    const double same_place = metres_per_unit ? duplicate_tolerance / *metres_per_unit : 1e-3;
    const auto repeats_previous = [&](std::size_t i) {
        if (i == 0 || i + 1 == path.size()) return false;
        const PathPoint& a = path[i - 1];
        const PathPoint& b = path[i];
        return std::hypot(a.x - b.x, a.y - b.y) < same_place &&
               std::abs(a.agl - b.agl) < duplicate_tolerance;
    };
    std::vector<MissionWaypoint> waypoints;
    for (std::size_t i = 0; i < path.size(); ++i) {
        if (repeats_previous(i)) continue;
        const PathPoint& p = path[i];
        MissionWaypoint w;
        w.name = i == 0 ? "start" : i + 1 == path.size() ? "goal" : std::to_string(i);
        w.position = frame.to_geographic(p.x, p.y);
        w.x = p.x;
        w.y = p.y;
        w.ground = ground_at(model, p.x, p.y, "waypoint " + w.name);
        w.agl = p.agl;
        w.amsl = w.ground + p.agl;
        w.relative = w.amsl - home_amsl;
        waypoints.push_back(w);
    }
    for (std::size_t i = 0; i + 1 < waypoints.size(); ++i)
        waypoints[i].leg_clearance = leg_clearance(model, waypoints[i], waypoints[i + 1]);
    return waypoints;
}

// A threat's cylinder on the map: centre, radius, top and its outline, a closed ring.
MissionThreat mission_threat(const PathModel& model, const GeographicFrame& frame, const Threat& t,
                             std::optional<double> metres_per_unit) {
    // Counter-clockwise on the ground: the map frame's y points north, the pixels' south.
    const double turn = model.mode == CostMode::reference ? -1.0 : 1.0;
    MissionThreat threat;
    threat.centre = frame.to_geographic(t.x, t.y);
    threat.radius = t.radius;
    if (metres_per_unit) threat.radius_metres = t.radius * *metres_per_unit;
    threat.top_amsl = t.top;
    for (std::size_t k = 0; k <= outline_points; ++k) {
        const double a =
            turn * 2.0 * std::numbers::pi * double(k % outline_points) / double(outline_points);
        threat.outline.push_back(
            frame.to_geographic(t.x + t.radius * std::cos(a), t.y + t.radius * std::sin(a)));
    }
    return threat;
}

// Yaw (param 4): ArduPilot ignores it on waypoints and writes 0; PX4 reads 0 as "face north",
// NaN as "keep the heading mode".
double item_yaw(const MissionOptions& options) {
    return options.firmware == Firmware::px4 ? std::numeric_limits<double>::quiet_NaN() : 0.0;
}

MissionItem takeoff_item(const Mission& m) {
    const MissionOptions& options = m.options;
    MissionItem takeoff;
    takeoff.command = mavlink::nav_takeoff;
    takeoff.frame = mavlink::frame_of(options.altitude_frame);
    // param 1: minimum pitch, which planes need and copters ignore.
    takeoff.params = {options.vehicle == VehicleType::plane ? 15.0 : 0.0, 0.0, 0.0,
                      item_yaw(options)};
    takeoff.latitude = m.home.latitude;
    takeoff.longitude = m.home.longitude;
    // Above home in every frame: home is on the ground, so above terrain there too.
    takeoff.altitude = options.altitude_frame == AltitudeFrame::amsl
                           ? m.home_amsl + *options.takeoff_altitude
                           : *options.takeoff_altitude;
    return takeoff;
}

MissionItem waypoint_item(const Mission& m, const MissionWaypoint& w) {
    MissionItem item;
    item.command = mavlink::nav_waypoint;
    item.frame = mavlink::frame_of(m.options.altitude_frame);
    item.params = {0.0, 0.0, 0.0, item_yaw(m.options)};
    item.latitude = w.position.latitude;
    item.longitude = w.position.longitude;
    item.altitude = m.altitude_in_frame(w);
    return item;
}

MissionItem land_item(const Mission& m) {
    const MissionOptions& options = m.options;
    const MissionWaypoint& goal = m.waypoints.back();
    MissionItem land;
    land.command = mavlink::nav_land;
    land.frame = mavlink::frame_of(options.altitude_frame);
    land.params = {0.0, 0.0, 0.0, item_yaw(options)};
    land.latitude = goal.position.latitude;
    land.longitude = goal.position.longitude;
    // The ground at the goal in the frame (the autopilot descends until it touches down).
    land.altitude = options.altitude_frame == AltitudeFrame::amsl       ? goal.ground
                    : options.altitude_frame == AltitudeFrame::relative ? goal.ground - m.home_amsl
                                                                        : 0.0;
    return land;
}

MissionItem return_to_launch_item(const Mission& m) {
    MissionItem rtl;
    rtl.command = mavlink::nav_return_to_launch;
    rtl.frame = mavlink::frame_of(m.options.altitude_frame);
    return rtl;
}

// The MAVLink items of a mission whose waypoints are set: take-off?, one per waypoint,
// land / RTL?
std::vector<MissionItem> mission_items(const Mission& m) {
    std::vector<MissionItem> items;
    if (m.options.takeoff_altitude) items.push_back(takeoff_item(m));
    for (const MissionWaypoint& w : m.waypoints)
        items.push_back(waypoint_item(m, w));
    if (m.options.finish == MissionFinish::land)
        items.push_back(land_item(m));
    else if (m.options.finish == MissionFinish::rtl)
        items.push_back(return_to_launch_item(m));
    return items;
}

}  // namespace

std::string to_string(AltitudeFrame frame) {
    switch (frame) {
        case AltitudeFrame::relative:
            return "relative";
        case AltitudeFrame::terrain:
            return "terrain";
        case AltitudeFrame::amsl:
            return "amsl";
    }
    return "?";
}
std::string to_string(MissionFinish finish) {
    switch (finish) {
        case MissionFinish::none:
            return "none";
        case MissionFinish::land:
            return "land";
        case MissionFinish::rtl:
            return "rtl";
    }
    return "?";
}
std::string to_string(VehicleType vehicle) {
    return vehicle == VehicleType::plane ? "plane" : "copter";
}
std::string to_string(Firmware firmware) {
    return firmware == Firmware::px4 ? "px4" : "ardupilot";
}

AltitudeFrame parse_altitude_frame(const std::string& text, const std::string& option) {
    return parse_name(
        text, option,
        std::array{AltitudeFrame::relative, AltitudeFrame::terrain, AltitudeFrame::amsl});
}
MissionFinish parse_mission_finish(const std::string& text, const std::string& option) {
    return parse_name(text, option,
                      std::array{MissionFinish::land, MissionFinish::rtl, MissionFinish::none});
}
VehicleType parse_vehicle_type(const std::string& text, const std::string& option) {
    return parse_name(text, option, std::array{VehicleType::copter, VehicleType::plane});
}
Firmware parse_firmware(const std::string& text, const std::string& option) {
    return parse_name(text, option, std::array{Firmware::ardupilot, Firmware::px4});
}

std::uint8_t mavlink::frame_of(AltitudeFrame frame) {
    switch (frame) {
        case AltitudeFrame::relative:
            return frame_global_relative_alt;
        case AltitudeFrame::terrain:
            return frame_global_terrain_alt;
        case AltitudeFrame::amsl:
            return frame_global;
    }
    return frame_global_relative_alt;
}

std::size_t Mission::lowest_leg() const {
    std::size_t lowest = 0;
    for (std::size_t i = 0; i < waypoints.size(); ++i)
        if (waypoints[i].leg_clearance &&
            (!waypoints[lowest].leg_clearance ||
             *waypoints[i].leg_clearance < *waypoints[lowest].leg_clearance))
            lowest = i;
    return lowest;
}

double Mission::altitude_in_frame(const MissionWaypoint& w) const {
    switch (options.altitude_frame) {
        case AltitudeFrame::relative:
            return w.relative;
        case AltitudeFrame::terrain:
            return w.agl;
        case AltitudeFrame::amsl:
            return w.amsl;
    }
    return w.relative;
}

void check_mission_options(const MissionOptions& options) {
    const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
    if (options.takeoff_altitude && !positive(*options.takeoff_altitude))
        throw Error(fmt::format("--takeoff {}: the take-off altitude must be > 0 metres above home",
                                *options.takeoff_altitude));
    if (!positive(options.cruise_speed))
        throw Error(fmt::format("--cruise-speed {}: expected m/s, > 0", options.cruise_speed));
    if (!positive(options.hover_speed))
        throw Error(fmt::format("--hover-speed {}: expected m/s, > 0", options.hover_speed));
}

Mission build_mission(const PathModel& model, const std::vector<PathPoint>& path,
                      const MissionOptions& options, double cost, bool feasible) {
    if (path.size() < 2) throw Error("a mission needs a path of at least start and goal");
    check_mission_options(options);
    const GeographicFrame frame(*model.terrain, model.mode);

    Mission m;
    m.name = model.scenario_name;
    m.scenario_file = model.scenario_file.string();
    m.mode = to_string(model.mode);
    m.plane_unit = model.xy_unit();
    m.cost = cost;
    m.feasible = feasible;
    m.options = options;

    const PathPoint& start = path.front();
    m.home = frame.to_geographic(start.x, start.y);
    m.home_amsl = ground_at(model, start.x, start.y, "the start");
    const std::optional<double> scale = metres_per_plane_unit(model);
    m.waypoints = mission_waypoints(model, frame, path, scale, m.home_amsl);
    for (const Threat& t : model.threats)
        m.threats.push_back(mission_threat(model, frame, t, scale));
    m.items = mission_items(m);
    return m;
}

}  // namespace starling::path_planning
