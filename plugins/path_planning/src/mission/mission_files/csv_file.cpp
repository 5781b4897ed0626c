// One row per waypoint, start to goal: where it is on Earth, its altitudes and its place in the
// plan's plane (map metres in safe mode, DEM pixels in reference mode, as the column names say),
// and the least height above the terrain along the leg to the next waypoint (empty for the goal).

#include "starling/path_planning/mission/mission_files.hpp"

#include <fmt/format.h>

namespace starling::path_planning {

std::string mission_csv_text(const Mission& mission) {
    const std::string& u = mission.plane_unit;
    std::string text = fmt::format(
        "waypoint,latitude,longitude,agl_m,amsl_m,relative_m,ground_m,x_{},y_{},"
        "leg_clearance_m\n",
        u, u);
    for (const MissionWaypoint& w : mission.waypoints)
        text += fmt::format("{},{:.10f},{:.10f},{:.4f},{:.4f},{:.4f},{:.4f},{:.6f},{:.6f},{}\n",
                            w.name, w.position.latitude, w.position.longitude, w.agl, w.amsl,
                            w.relative, w.ground, w.x, w.y,
                            w.leg_clearance ? fmt::format("{:.4f}", *w.leg_clearance) : "");
    return text;
}

}  // namespace starling::path_planning
