#include "starling/path_planning/cost/no_fly_zones.hpp"

#include "starling/path_planning/scenario/path_model.hpp"
#include "starling/path_planning/terrain/geographic_frame.hpp"
#include "terrain/gdal_support.hpp"

#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace starling::path_planning {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
using Point = std::array<double, 2>;

double cross(Point o, Point a, Point b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Even-odd rule over every ring: holes come out right.
bool inside(const NoFlyZonesTerm::Polygon& rings, Point p) {
    bool in = false;
    for (const auto& ring : rings)
        for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
            const Point& a = ring[i];
            const Point& b = ring[j];
            if ((a[1] > p[1]) != (b[1] > p[1]) &&
                p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0])
                in = !in;
        }
    return in;
}

double point_segment_distance(Point p, Point a, Point b) {
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double length2 = dx * dx + dy * dy;
    double t = length2 > 0.0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    return std::hypot(p[0] - (a[0] + t * dx), p[1] - (a[1] + t * dy));
}

// Where on a-b (0..1) it crosses c-d, if it does.
bool crossing(Point a, Point b, Point c, Point d, double& t) {
    const double denominator = (b[0] - a[0]) * (d[1] - c[1]) - (b[1] - a[1]) * (d[0] - c[0]);
    if (denominator == 0.0) return false;  // parallel: touching along an edge adds no length
    t = ((c[0] - a[0]) * (d[1] - c[1]) - (c[1] - a[1]) * (d[0] - c[0])) / denominator;
    const double u = ((c[0] - a[0]) * (b[1] - a[1]) - (c[1] - a[1]) * (b[0] - a[0])) / denominator;
    return t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0;
}

double segment_distance(Point a, Point b, Point c, Point d) {
    const bool apart = (cross(a, b, c) > 0.0) == (cross(a, b, d) > 0.0) ||
                       (cross(c, d, a) > 0.0) == (cross(c, d, b) > 0.0);
    if (!apart) return 0.0;
    return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                     point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
}

// The polygons of every layer of a vector file, in WGS84 longitude and latitude.
std::vector<std::vector<std::vector<GeographicPoint>>> read_polygons(
    const std::filesystem::path& file) {
    detail::ensure_gdal_registered();
    detail::QuietGdalErrors quiet;
    detail::Dataset dataset(GDALDataset::Open(file.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
    if (!dataset)
        throw Error(fmt::format("cannot read '{}' as a vector file: {}", file.string(),
                                detail::QuietGdalErrors::last_message()));
    OGRSpatialReference wgs84;
    wgs84.SetWellKnownGeogCS("WGS84");
    wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // x longitude, y latitude
    std::vector<std::vector<std::vector<GeographicPoint>>> out;
    for (OGRLayer* layer : dataset->GetLayers()) {
        std::unique_ptr<OGRCoordinateTransformation> to_wgs84;
        if (const OGRSpatialReference* crs = layer->GetSpatialRef(); crs && !crs->IsSame(&wgs84)) {
            OGRSpatialReference source(*crs);
            source.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
            to_wgs84.reset(OGRCreateCoordinateTransformation(&source, &wgs84));
            if (!to_wgs84)
                throw Error(
                    fmt::format("'{}': layer '{}' has a CRS that cannot be transformed "
                                "to WGS84",
                                file.string(), layer->GetName()));
        }
        const auto add = [&](const OGRPolygon& polygon) {
            std::vector<std::vector<GeographicPoint>> rings;
            for (const OGRLinearRing* ring : polygon) {
                std::vector<GeographicPoint> points;
                for (int i = 0; i < ring->getNumPoints(); ++i) {
                    double x = ring->getX(i), y = ring->getY(i);
                    if (to_wgs84 && !to_wgs84->Transform(1, &x, &y))
                        throw Error(
                            fmt::format("'{}': a point of layer '{}' cannot be "
                                        "transformed to WGS84",
                                        file.string(), layer->GetName()));
                    if (!std::isfinite(x) || !std::isfinite(y) || std::abs(y) > 90.0)
                        throw Error(
                            fmt::format("'{}': layer '{}' has a point ({}, {}) that is "
                                        "not a longitude and latitude",
                                        file.string(), layer->GetName(), x, y));
                    points.push_back({y, x});
                }
                if (points.size() >= 3) rings.push_back(std::move(points));
            }
            if (!rings.empty()) out.push_back(std::move(rings));
        };
        for (const auto& feature : *layer) {
            const OGRGeometry* g = feature->GetGeometryRef();
            if (!g) continue;
            switch (wkbFlatten(g->getGeometryType())) {
                case wkbPolygon:
                    add(*g->toPolygon());
                    break;
                case wkbMultiPolygon:
                    for (const OGRPolygon* p : *g->toMultiPolygon())
                        add(*p);
                    break;
                default:
                    throw Error(fmt::format(
                        "'{}': feature {} of layer '{}' is a {}, not a "
                        "polygon",
                        file.string(), feature->GetFID(), layer->GetName(), g->getGeometryName()));
            }
        }
    }
    if (out.empty()) throw Error(fmt::format("'{}' holds no polygon", file.string()));
    return out;
}

}  // namespace

NoFlyZonesTerm::NoFlyZonesTerm(std::vector<Polygon> polygons, double margin) : margin_(margin) {
    for (Polygon& p : polygons) {
        SegmentBox box{infinity, -infinity, infinity, -infinity};
        for (const Ring& ring : p)
            for (const Point& q : ring)
                box = {std::min(box.x_min, q[0]), std::max(box.x_max, q[0]),
                       std::min(box.y_min, q[1]), std::max(box.y_max, q[1])};
        box = {box.x_min - margin, box.x_max + margin, box.y_min - margin, box.y_max + margin};
        zones_.push_back({std::move(p), box});
    }
}

double NoFlyZonesTerm::intrusion(std::size_t p, Point a, Point b) const {
    const Polygon& rings = zones_[p].rings;
    // The segment cut where it crosses any ring; each piece is inside or outside as a whole.
    crossings_.assign({0.0, 1.0});
    for (const Ring& ring : rings)
        for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
            double t;
            if (crossing(a, b, ring[j], ring[i], t)) crossings_.push_back(t);
        }
    std::sort(crossings_.begin(), crossings_.end());
    const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
    double inside_length = 0.0;
    bool any_inside = false;
    for (std::size_t k = 0; k + 1 < crossings_.size(); ++k) {
        const double t = (crossings_[k] + crossings_[k + 1]) / 2.0;
        if (inside(rings, {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])})) {
            any_inside = true;
            inside_length += (crossings_[k + 1] - crossings_[k]) * length;
        }
    }
    if (any_inside) return inside_length + margin_;
    if (margin_ <= 0.0) return 0.0;
    double nearest = infinity;
    for (const Ring& ring : rings)
        for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++)
            nearest = std::min(nearest, segment_distance(a, b, ring[j], ring[i]));
    return nearest < margin_ ? margin_ - nearest : 0.0;
}

TermValue NoFlyZonesTerm::evaluate(const PathGeometry& path, bool stop_early,
                                   double& violation) const {
    double total = 0.0;
    for (std::size_t p = 0; p < zones_.size(); ++p) {
        const SegmentBox& zone = zones_[p].box;
        for (std::size_t s = 0; s < path.segments(); ++s) {
            const SegmentBox& box = path.box[s];
            if (box.x_max < zone.x_min || box.x_min > zone.x_max || box.y_max < zone.y_min ||
                box.y_min > zone.y_max)
                continue;
            const double depth =
                intrusion(p, {path.x[s], path.y[s]}, {path.x[s + 1], path.y[s + 1]});
            if (depth > 0.0 && stop_early) return {infinity, 0.0};
            total += depth;
        }
    }
    violation += total;
    return {total > 0.0 ? infinity : 0.0, 0.0};
}

CostTermEntry no_fly_zones_entry() {
    return {{"no-fly-zones",
             "polygons the path must keep out of, from a vector file (GeoJSON, KML, Shapefile, "
             "GeoPackage); hard: entering one, or passing closer than the margin, is infeasible",
             {text_parameter("file", std::nullopt,
                             "the polygons: any vector file GDAL reads, relative to the "
                             "scenario's folder; coordinates in the file's CRS (GeoJSON: WGS84)"),
              real_parameter("margin", 0.0, 0.0, {}, "keep this far from every polygon (metres)")}},
            "",
            1.0,
            [](const CostTermContext& c) {
                const PathModel& m = c.model;
                std::filesystem::path file = c.parameters.text("file");
                if (file.is_relative()) file = m.scenario_file.parent_path() / file;
                const GeographicFrame frame(*m.terrain, m.mode);
                std::vector<NoFlyZonesTerm::Polygon> polygons;
                for (const auto& rings : read_polygons(file)) {
                    NoFlyZonesTerm::Polygon polygon;
                    for (const auto& ring : rings) {
                        NoFlyZonesTerm::Ring plane;
                        for (const GeographicPoint& g : ring)
                            plane.push_back(frame.to_plane(g));
                        polygon.push_back(std::move(plane));
                    }
                    polygons.push_back(std::move(polygon));
                }
                return std::make_unique<NoFlyZonesTerm>(std::move(polygons),
                                                        c.parameters.real("margin"));
            }};
}

}  // namespace starling::path_planning
