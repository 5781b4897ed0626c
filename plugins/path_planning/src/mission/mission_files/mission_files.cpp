// Picking a mission file's format by its extension, and writing it whole or not at all.

#include "starling/path_planning/mission/mission_files.hpp"

#include "starling/core/error.hpp"
#include "starling/experiment/results.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace starling::path_planning {

namespace {

struct FormatName {
    const char* extension;
    MissionFormat format;
};
constexpr FormatName formats[] = {{".waypoints", MissionFormat::waypoints},
                                  {".plan", MissionFormat::qgc_plan},
                                  {".kml", MissionFormat::kml},
                                  {".geojson", MissionFormat::geojson},
                                  {".csv", MissionFormat::csv}};

}  // namespace

std::optional<MissionFormat> mission_format_of(const std::filesystem::path& file) {
    std::string extension = file.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    for (const FormatName& f : formats)
        if (extension == f.extension) return f.format;
    return std::nullopt;
}

MissionFormat require_mission_format(const std::filesystem::path& file) {
    if (const auto format = mission_format_of(file)) return *format;
    std::string list;
    for (const FormatName& f : formats)
        list += (list.empty() ? "" : ", ") + std::string(f.extension);
    throw Error(fmt::format("--export '{}': unknown format '{}'; the extension picks it, one of {}",
                            file.string(), file.extension().string(), list));
}

std::string mission_text(const Mission& mission, MissionFormat format) {
    switch (format) {
        case MissionFormat::waypoints:
            return waypoints_text(mission);
        case MissionFormat::qgc_plan:
            return qgc_plan_text(mission);
        case MissionFormat::kml:
            return kml_text(mission);
        case MissionFormat::geojson:
            return geojson_text(mission);
        case MissionFormat::csv:
            return mission_csv_text(mission);
    }
    throw Error("unknown mission format");
}

void write_mission(const Mission& mission, const std::filesystem::path& file) {
    const std::string text = mission_text(mission, require_mission_format(file));
    std::error_code ec;
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
    results::write_file_atomically(file, text);
}

}  // namespace starling::path_planning
