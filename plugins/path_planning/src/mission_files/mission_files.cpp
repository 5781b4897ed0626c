// Picking a mission file's format by its extension, and writing it whole or not at all.

#include "starling/path_planning/mission_files.hpp"

#include "starling/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <fstream>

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

std::string mission_format_list() {
    std::string list;
    for (const FormatName& f : formats)
        list += (list.empty() ? "" : ", ") + std::string(f.extension);
    return list;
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
    const auto format = mission_format_of(file);
    if (!format)
        throw Error(
            fmt::format("--export '{}': unknown format '{}'; the extension picks it, one "
                        "of {}",
                        file.string(), file.extension().string(), mission_format_list()));
    const std::string text = mission_text(mission, *format);
    std::error_code ec;
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
    const std::filesystem::path partial = file.string() + ".partial";
    {
        std::ofstream out(partial, std::ios::binary);
        out << text;
        out.flush();
        if (!out) throw Error(fmt::format("cannot write '{}'", partial.string()));
    }
    std::filesystem::rename(partial, file, ec);
    if (ec) {
        const std::string reason = ec.message();
        std::filesystem::remove(partial, ec);
        throw Error(fmt::format("cannot write '{}': {}", file.string(), reason));
    }
}

}  // namespace starling::path_planning
