#pragma once
// A Mission (mission.hpp) as the files ground stations and GIS tools open, one writer per format
// (src/mission_files/). The format follows the file's extension:
//   .waypoints  Mission Planner / ArduPilot "QGC WPL 110" text
//   .plan       QGroundControl's JSON plan
//   .kml        Google Earth: path, waypoints and threats at absolute altitudes
//   .geojson    QGIS and other GIS: path, waypoints, threats as features with their properties
//   .csv        one row per waypoint: latitude, longitude, altitudes, plane coordinates

#include "starling/path_planning/mission/mission.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace starling::path_planning {

enum class MissionFormat { waypoints, qgc_plan, kml, geojson, csv };

// The format an extension names (case-insensitive); nullopt for any other.
std::optional<MissionFormat> mission_format_of(const std::filesystem::path& file);
// The format of `file`; throws starling::Error naming the file and the accepted extensions when
// its extension is none of them.
MissionFormat require_mission_format(const std::filesystem::path& file);

std::string waypoints_text(const Mission& mission);
std::string qgc_plan_text(const Mission& mission);
std::string kml_text(const Mission& mission);
std::string geojson_text(const Mission& mission);
std::string mission_csv_text(const Mission& mission);
std::string mission_text(const Mission& mission, MissionFormat format);

// Writes `mission` to `file` in the format of its extension, whole or not at all (a temporary
// file renamed into place). Throws starling::Error naming the file when the extension is not
// one of the formats or the file cannot be written.
void write_mission(const Mission& mission, const std::filesystem::path& file);

}  // namespace starling::path_planning
