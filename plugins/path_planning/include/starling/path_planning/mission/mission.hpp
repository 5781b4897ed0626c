#pragma once
// A planned path as a flight mission: every point placed on Earth (WGS84) with its altitudes in
// the three frames, the MAVLink mission items a ground station loads, and the threats as
// outlines. mission_files.hpp writes one Mission in each file format; docs/missions.md is the
// user's guide.
//
// Home is the start's position on the ground (the take-off point). Each waypoint's altitudes
// come from the plan's own terrain lookup (the mode's), so that the mission flies the path the
// cost was computed for:
//   amsl     = ground + agl
//   relative = amsl - home_amsl   (MAV_FRAME_GLOBAL_RELATIVE_ALT, Mission Planner's default)
//   terrain  = agl                (MAV_FRAME_GLOBAL_TERRAIN_ALT)

#include "starling/path_planning/problem/uav_path_problem.hpp"
#include "starling/path_planning/scenario/path_model.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace starling::path_planning {

enum class AltitudeFrame { relative, terrain, amsl };
enum class MissionFinish { none, land, rtl };
enum class VehicleType { copter, plane };
enum class Firmware { ardupilot, px4 };

std::string to_string(AltitudeFrame frame);
std::string to_string(MissionFinish finish);
std::string to_string(VehicleType vehicle);
std::string to_string(Firmware firmware);
// Parse the names above; throw starling::Error naming `option` and the accepted names.
AltitudeFrame parse_altitude_frame(const std::string& text, const std::string& option);
MissionFinish parse_mission_finish(const std::string& text, const std::string& option);
VehicleType parse_vehicle_type(const std::string& text, const std::string& option);
Firmware parse_firmware(const std::string& text, const std::string& option);

struct MissionOptions {
    AltitudeFrame altitude_frame = AltitudeFrame::relative;
    // A take-off item first, climbing to this many metres above home.
    std::optional<double> takeoff_altitude;
    MissionFinish finish = MissionFinish::none;
    VehicleType vehicle = VehicleType::copter;
    Firmware firmware = Firmware::ardupilot;
    double cruise_speed = 15.0;  // m/s, for QGroundControl's time estimates
    double hover_speed = 5.0;    // m/s
};

// Throws starling::Error naming the option when a value is out of range (a take-off altitude or
// a speed not > 0). build_mission calls it; a command calls it to fail before planning.
void check_mission_options(const MissionOptions& options);

struct MissionWaypoint {
    std::string name;  // "start", "1", ..., "goal"
    GeographicPoint position;
    double x = 0.0;  // the plan's plane (the mode's units: metres or pixels)
    double y = 0.0;
    double ground = 0.0;  // terrain height under it, metres AMSL
    double agl = 0.0;
    double amsl = 0.0;
    double relative = 0.0;  // above home
    // The least height above the terrain along the straight leg to the next waypoint, sampled
    // at half the DEM's pixel size (none for the goal): the check to make before flying.
    std::optional<double> leg_clearance;
};

struct MissionThreat {
    GeographicPoint centre;
    double radius = 0.0;                   // the plan's units
    std::optional<double> radius_metres;   // when the plane is metric
    std::optional<double> top_amsl;        // none: no top (reaches up without limit)
    std::vector<GeographicPoint> outline;  // closed ring (first == last), counter-clockwise
};

// MAVLink MAV_CMD and MAV_FRAME values the missions use.
namespace mavlink {
inline constexpr std::uint16_t nav_waypoint = 16;
inline constexpr std::uint16_t nav_return_to_launch = 20;
inline constexpr std::uint16_t nav_land = 21;
inline constexpr std::uint16_t nav_takeoff = 22;
inline constexpr std::uint8_t frame_global = 0;               // altitude AMSL
inline constexpr std::uint8_t frame_global_relative_alt = 3;  // above home
inline constexpr std::uint8_t frame_global_terrain_alt = 10;  // above terrain
inline constexpr int autopilot_ardupilot = 3;                 // MAV_AUTOPILOT_ARDUPILOTMEGA
inline constexpr int autopilot_px4 = 12;                      // MAV_AUTOPILOT_PX4
inline constexpr int type_fixed_wing = 1;                     // MAV_TYPE
inline constexpr int type_quadrotor = 2;
std::uint8_t frame_of(AltitudeFrame frame);
}  // namespace mavlink

// One MAVLink mission item as ground stations store it. NaN params mean "unset".
struct MissionItem {
    std::uint16_t command = mavlink::nav_waypoint;
    std::uint8_t frame = mavlink::frame_global_relative_alt;
    std::array<double, 4> params{};
    double latitude = 0.0;
    double longitude = 0.0;
    double altitude = 0.0;  // in `frame`
};

struct Mission {
    std::string name;
    std::string description;
    std::string scenario_file;
    std::string mode;
    std::string plane_unit;  // "m" or "px"
    double cost = 0.0;
    bool feasible = false;
    MissionOptions options;
    GeographicPoint home;
    double home_amsl = 0.0;
    // start, the path's points, goal; a point on top of the one before it is left out.
    std::vector<MissionWaypoint> waypoints;
    std::vector<MissionThreat> threats;
    std::vector<MissionItem> items;  // take-off?, one per waypoint, land / RTL?

    double altitude_in_frame(const MissionWaypoint& w) const;
    // The waypoint whose leg passes lowest over the terrain (index into waypoints).
    std::size_t lowest_leg() const;
};

// Places `path` (start ... goal, as UavPathProblem::path returns it) on Earth. Throws
// starling::Error when the terrain has no place on Earth or an option is out of range.
Mission build_mission(const PathModel& model, const std::vector<PathPoint>& path,
                      const MissionOptions& options, double cost, bool feasible);

}  // namespace starling::path_planning
