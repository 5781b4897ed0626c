// Google Earth (KML 2.2, written with libkml): the path as a 3D line at absolute altitudes with
// a curtain down to the ground, each waypoint as a placemark, each threat as an extruded outline
// (up to its top, or to 100 m above the path when it has none), and home on the ground.

#include "starling/path_planning/mission/mission_files.hpp"

#include "starling/core/error.hpp"

#include <algorithm>
#include <cstdint>

#include <fmt/format.h>
#include <kml/dom.h>
#include <kml/engine.h>

namespace starling::path_planning {

namespace {

kmldom::KmlFactory& factory() {
    return *kmldom::KmlFactory::GetFactory();
}

kmldom::StylePtr style(const std::string& id, kmlbase::Color32 line, double width,
                       kmlbase::Color32 fill) {
    kmldom::StylePtr s = factory().CreateStyle();
    s->set_id(id);
    kmldom::LineStylePtr l = factory().CreateLineStyle();
    l->set_color(line);
    l->set_width(width);
    s->set_linestyle(l);
    kmldom::PolyStylePtr p = factory().CreatePolyStyle();
    p->set_color(fill);
    s->set_polystyle(p);
    return s;
}

kmldom::PlacemarkPtr placemark(const std::string& name, const std::string& description,
                               const std::string& style_id, const kmldom::GeometryPtr& geometry) {
    kmldom::PlacemarkPtr p = factory().CreatePlacemark();
    p->set_name(name);
    p->set_description(description);
    p->set_styleurl("#" + style_id);
    p->set_geometry(geometry);
    return p;
}

kmldom::FolderPtr folder(const std::string& name) {
    kmldom::FolderPtr f = factory().CreateFolder();
    f->set_name(name);
    return f;
}

std::string altitudes(const MissionWaypoint& w) {
    return fmt::format(
        "{:.1f} m above ground, {:.1f} m AMSL, {:.1f} m above home (ground "
        "{:.1f} m AMSL){}",
        w.agl, w.amsl, w.relative, w.ground,
        w.leg_clearance ? fmt::format("; the leg to the next waypoint passes at "
                                      "least {:.1f} m above the DEM",
                                      *w.leg_clearance)
                        : std::string());
}

// XML 1.0 text: valid UTF-8 without the characters XML forbids (C0 controls other than tab,
// line feed and carriage return; U+FFFE, U+FFFF). A scenario's name or path may hold any bytes;
// each one that does not fit becomes U+FFFD, so the file always parses (found by fuzzing:
// fuzz/regressions/mission_writers/).
std::string xml_text(const std::string& in) {
    static const std::string replacement = "\xEF\xBF\xBD";
    std::string out;
    out.reserve(in.size());
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(in[i]); };
    for (std::size_t i = 0; i < in.size();) {
        const unsigned char c = byte(i);
        std::size_t length = c < 0x80           ? 1
                             : (c >> 5) == 0x6  ? 2
                             : (c >> 4) == 0xE  ? 3
                             : (c >> 3) == 0x1E ? 4
                                                : 0;
        std::uint32_t code = length == 1   ? c
                             : length == 2 ? c & 0x1F
                             : length == 3 ? c & 0x0F
                                           : c & 0x07;
        bool valid = length > 0 && i + length <= in.size();
        for (std::size_t k = 1; valid && k < length; ++k) {
            valid = (byte(i + k) & 0xC0) == 0x80;
            code = (code << 6) | (byte(i + k) & 0x3F);
        }
        static constexpr std::uint32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
        if (valid)
            valid = code >= smallest[length] && code <= 0x10FFFF &&
                    !(code >= 0xD800 && code <= 0xDFFF) && code != 0xFFFE && code != 0xFFFF &&
                    !(code < 0x20 && code != 0x09 && code != 0x0A && code != 0x0D);
        if (valid) {
            out.append(in, i, length);
            i += length;
        } else {
            out += replacement;
            ++i;
        }
    }
    return out;
}

}  // namespace

// Long but flat: libkml's DOM is built element by element, one block per folder of the file
// (path, waypoints, threats), as the file reads.
std::string kml_text(const Mission& mission) {
    kmldom::DocumentPtr document = factory().CreateDocument();
    document->set_name(xml_text(mission.name));
    document->set_description(
        fmt::format("Planned by starling on scenario {} ({} mode): cost {:.6g}, {}. Altitudes are "
                    "AMSL from the planner's DEM; Google Earth's own terrain may differ from it.",
                    xml_text(mission.scenario_file), xml_text(mission.mode), mission.cost,
                    mission.feasible ? "feasible" : "INFEASIBLE"));
    // KML colours are aabbggrr.
    document->add_styleselector(style("path", kmlbase::Color32(0xff, 0x00, 0x00, 0xff), 3.0,
                                      kmlbase::Color32(0x40, 0x00, 0x00, 0xff)));
    document->add_styleselector(style("waypoint", kmlbase::Color32(0xff, 0xff, 0xff, 0x00), 1.0,
                                      kmlbase::Color32(0x00, 0x00, 0x00, 0x00)));
    document->add_styleselector(style("threat", kmlbase::Color32(0xff, 0x00, 0x80, 0xff), 2.0,
                                      kmlbase::Color32(0x60, 0x00, 0x80, 0xff)));

    {
        kmldom::CoordinatesPtr c = factory().CreateCoordinates();
        c->add_latlngalt(mission.home.latitude, mission.home.longitude, mission.home_amsl);
        kmldom::PointPtr point = factory().CreatePoint();
        point->set_coordinates(c);
        point->set_altitudemode(kmldom::ALTITUDEMODE_CLAMPTOGROUND);
        document->add_feature(placemark(
            "home", fmt::format("take-off point, ground {:.1f} m AMSL", mission.home_amsl),
            "waypoint", point));
    }

    kmldom::FolderPtr path_folder = folder("Path");
    {
        kmldom::CoordinatesPtr c = factory().CreateCoordinates();
        for (const MissionWaypoint& w : mission.waypoints)
            c->add_latlngalt(w.position.latitude, w.position.longitude, w.amsl);
        kmldom::LineStringPtr line = factory().CreateLineString();
        line->set_coordinates(c);
        line->set_altitudemode(kmldom::ALTITUDEMODE_ABSOLUTE);
        line->set_extrude(true);  // a curtain to the ground shows the clearance
        path_folder->add_feature(placemark(
            "path",
            fmt::format("{} waypoints, start to goal, straight segments", mission.waypoints.size()),
            "path", line));
    }
    document->add_feature(path_folder);

    kmldom::FolderPtr waypoint_folder = folder("Waypoints");
    for (const MissionWaypoint& w : mission.waypoints) {
        kmldom::CoordinatesPtr c = factory().CreateCoordinates();
        c->add_latlngalt(w.position.latitude, w.position.longitude, w.amsl);
        kmldom::PointPtr point = factory().CreatePoint();
        point->set_coordinates(c);
        point->set_altitudemode(kmldom::ALTITUDEMODE_ABSOLUTE);
        waypoint_folder->add_feature(placemark(w.name, altitudes(w), "waypoint", point));
    }
    document->add_feature(waypoint_folder);

    // A threat without a top reaches up without limit; it is drawn as a wall up to 100 m above
    // the path's highest point, so that in 3D the path is seen to pass beside it.
    double highest = mission.home_amsl;
    for (const MissionWaypoint& w : mission.waypoints)
        highest = std::max(highest, w.amsl);
    const double unlimited_top = highest + 100.0;
    kmldom::FolderPtr threat_folder = folder("Threats");
    for (std::size_t i = 0; i < mission.threats.size(); ++i) {
        const MissionThreat& t = mission.threats[i];
        kmldom::CoordinatesPtr c = factory().CreateCoordinates();
        for (const GeographicPoint& p : t.outline)
            c->add_latlngalt(p.latitude, p.longitude, t.top_amsl.value_or(unlimited_top));
        kmldom::LinearRingPtr ring = factory().CreateLinearRing();
        ring->set_coordinates(c);
        kmldom::OuterBoundaryIsPtr boundary = factory().CreateOuterBoundaryIs();
        boundary->set_linearring(ring);
        kmldom::PolygonPtr polygon = factory().CreatePolygon();
        polygon->set_outerboundaryis(boundary);
        polygon->set_altitudemode(kmldom::ALTITUDEMODE_ABSOLUTE);
        polygon->set_extrude(true);
        const std::string radius = t.radius_metres
                                       ? fmt::format("{:.1f} m", *t.radius_metres)
                                       : fmt::format("{:.6g} {}", t.radius, mission.plane_unit);
        const std::string top = t.top_amsl ? fmt::format("top {:.1f} m AMSL", *t.top_amsl)
                                           : std::string(
                                                 "no top: reaches up without limit "
                                                 "(drawn to 100 m above the path)");
        threat_folder->add_feature(placemark(fmt::format("threat {}", i + 1),
                                             fmt::format("radius {}, {}", radius, top), "threat",
                                             polygon));
    }
    document->add_feature(threat_folder);

    kmldom::KmlPtr kml = factory().CreateKml();
    kml->set_feature(document);
    // KmlFile adds the XML declaration and the KML 2.2 namespace.
    kmlengine::KmlFilePtr file = kmlengine::KmlFile::CreateFromImport(kml);
    std::string text;
    if (!file || !file->SerializeToString(&text)) throw Error("libkml could not serialise the KML");
    return text;
}

}  // namespace starling::path_planning
