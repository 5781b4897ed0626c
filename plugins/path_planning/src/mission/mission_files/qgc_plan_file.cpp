// QGroundControl's plan (JSON, fileType "Plan", version 1; mission version 2). Each mission item
// is a SimpleItem holding the MAVLink item (command, frame, seven params with latitude,
// longitude and altitude last; NaN written as null, as QGroundControl does) and QGC's own
// altitude fields. The threats without a top go in the geofence as exclusion circles, so that
// they show on QGroundControl's map and, if the fence is uploaded and enabled, the autopilot
// keeps out; a threat with a top is left out, since the path may fly over it.

#include "starling/path_planning/mission/mission_files.hpp"

#include "starling/experiment/results.hpp"

#include <nlohmann/json.hpp>

namespace starling::path_planning {

namespace {

using nlohmann::json;

using results::number_or_null;

// QGroundControl's AltMode: 1 relative, 2 absolute (AMSL), 4 terrain frame.
int qgc_altitude_mode(AltitudeFrame frame) {
    switch (frame) {
        case AltitudeFrame::relative:
            return 1;
        case AltitudeFrame::amsl:
            return 2;
        case AltitudeFrame::terrain:
            return 4;
    }
    return 1;
}

}  // namespace

std::string qgc_plan_text(const Mission& mission) {
    const int altitude_mode = qgc_altitude_mode(mission.options.altitude_frame);
    json items = json::array();
    for (std::size_t i = 0; i < mission.items.size(); ++i) {
        const MissionItem& item = mission.items[i];
        const bool positioned = item.command != mavlink::nav_return_to_launch;
        json params = json::array();
        for (double p : item.params)
            params.push_back(number_or_null(p));
        params.push_back(item.latitude);
        params.push_back(item.longitude);
        params.push_back(item.altitude);
        json entry = {{"type", "SimpleItem"}, {"autoContinue", true}, {"command", item.command},
                      {"doJumpId", i + 1},    {"frame", item.frame},  {"params", params}};
        if (positioned) {
            entry["Altitude"] = item.altitude;
            entry["AltitudeMode"] = altitude_mode;
            entry["AMSLAltAboveTerrain"] = nullptr;
        }
        items.push_back(std::move(entry));
    }
    json circles = json::array();
    for (const MissionThreat& t : mission.threats)
        // A threat with a top may be overflown, which a (two-dimensional) fence would forbid.
        if (t.radius_metres && !t.top_amsl)
            circles.push_back({{"circle",
                                {{"center", {t.centre.latitude, t.centre.longitude}},
                                 {"radius", *t.radius_metres}}},
                               {"inclusion", false},
                               {"version", 1}});
    const bool plane = mission.options.vehicle == VehicleType::plane;
    const json plan = {
        {"fileType", "Plan"},
        {"version", 1},
        {"groundStation", "QGroundControl"},
        {"mission",
         {{"version", 2},
          {"firmwareType", mission.options.firmware == Firmware::px4
                               ? mavlink::autopilot_px4
                               : mavlink::autopilot_ardupilot},
          {"vehicleType", plane ? mavlink::type_fixed_wing : mavlink::type_quadrotor},
          {"cruiseSpeed", mission.options.cruise_speed},
          {"hoverSpeed", mission.options.hover_speed},
          {"globalPlanAltitudeMode", altitude_mode},
          {"plannedHomePosition",
           {mission.home.latitude, mission.home.longitude, mission.home_amsl}},
          {"items", items}}},
        {"geoFence", {{"version", 2}, {"circles", circles}, {"polygons", json::array()}}},
        {"rallyPoints", {{"version", 2}, {"points", json::array()}}},
    };
    return plan.dump(4, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace starling::path_planning
