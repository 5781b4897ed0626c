// Mission Planner / ArduPilot "QGC WPL 110": a header line, then one line per mission item of
// twelve tab-separated fields
//   index, current, frame, command, param1..param4, latitude, longitude, altitude, autocontinue
// with latitude before longitude, as Mission Planner and pymavlink's mavwp read them. Line 0 is
// the home position (frame 0: its altitude is AMSL), as Mission Planner writes it.

#include "starling/path_planning/mission/mission_files.hpp"

#include <fmt/format.h>

namespace starling::path_planning {

namespace {

// 1e-9 degrees is 0.1 mm on the ground; altitudes to the millimetre.
std::string item_line(std::size_t index, bool current, const MissionItem& item) {
    return fmt::format(
        "{}\t{}\t{}\t{}\t{:.8g}\t{:.8g}\t{:.8g}\t{:.8g}\t{:.9f}\t{:.9f}\t{:.3f}\t1\n", index,
        current ? 1 : 0, int(item.frame), item.command, item.params[0], item.params[1],
        item.params[2], item.params[3], item.latitude, item.longitude, item.altitude);
}

}  // namespace

std::string waypoints_text(const Mission& mission) {
    std::string text = "QGC WPL 110\n";
    MissionItem home;
    home.command = mavlink::nav_waypoint;
    home.frame = mavlink::frame_global;
    home.latitude = mission.home.latitude;
    home.longitude = mission.home.longitude;
    home.altitude = mission.home_amsl;
    text += item_line(0, true, home);
    for (std::size_t i = 0; i < mission.items.size(); ++i)
        text += item_line(i + 1, false, mission.items[i]);
    return text;
}

}  // namespace starling::path_planning
