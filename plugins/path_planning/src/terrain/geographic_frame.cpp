#include "starling/path_planning/terrain/geographic_frame.hpp"

#include "starling/core/error.hpp"

#include <gdal.h>
#include <ogr_spatialref.h>

#include <fmt/format.h>

#include <cmath>

namespace starling::path_planning {

namespace {

struct TransformDeleter {
    void operator()(OGRCoordinateTransformation* t) const {
        OGRCoordinateTransformation::DestroyCT(t);
    }
};
using TransformPointer = std::unique_ptr<OGRCoordinateTransformation, TransformDeleter>;

std::array<double, 2> apply(const GeoTransform& g, double x, double y) {
    return {g[0] + x * g[1] + y * g[2], g[3] + x * g[4] + y * g[5]};
}

}  // namespace

// OGR transformations keep PROJ state and are not safe to share between threads; a frame is
// meant to be used by one thread at a time (scenario loading, exporting).
struct GeographicFrame::Transforms {
    OGRSpatialReference plane_crs;
    OGRSpatialReference wgs84;
    TransformPointer to_wgs84;
    TransformPointer from_wgs84;
};

GeographicFrame::GeographicFrame(const Terrain& terrain, CostMode mode)
    : transforms_(std::make_unique<Transforms>()) {
    const Georeference& geo = terrain.georeference();
    if (mode == CostMode::reference) {
        // The raster as stored (a DEM's own CRS and geotransform; a built-in grid's own).
        const bool dem = !geo.source_crs_wkt.empty();
        crs_wkt_ = dem ? geo.source_crs_wkt : geo.crs_wkt;
        const GeoTransform& gt = dem ? geo.source_geotransform : geo.geotransform;
        plane_to_crs_ = {gt[0] - 0.5 * gt[1] - 0.5 * gt[2], gt[1], gt[2],
                         gt[3] - 0.5 * gt[4] - 0.5 * gt[5], gt[4], gt[5]};
    } else {
        crs_wkt_ = geo.crs_wkt;
        plane_to_crs_ = {geo.origin_easting, 1.0, 0.0, geo.origin_northing, 0.0, 1.0};
    }
    if (crs_wkt_.empty())
        throw Error(fmt::format(
            "the terrain ({}) has no place on Earth, so latitude/longitude cannot be used with it; "
            "give a DEM with a CRS, or an 'origin' {{latitude, longitude}} for a built-in terrain",
            terrain.origin().description));
    if (!GDALInvGeoTransform(plane_to_crs_.data(), crs_to_plane_.data()))
        throw Error("the terrain's geotransform cannot be inverted");

    Transforms& t = *transforms_;
    if (t.plane_crs.importFromWkt(crs_wkt_.c_str()) != OGRERR_NONE)
        throw Error("the terrain's CRS cannot be read by OGR");
    if (t.wgs84.importFromEPSG(4326) != OGRERR_NONE)
        throw Error("OGR does not know EPSG:4326 (is the PROJ database installed?)");
    // Longitude before latitude on the geographic side, easting before northing on the other,
    // whatever order the CRS definitions declare.
    t.plane_crs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    t.wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    t.to_wgs84.reset(OGRCreateCoordinateTransformation(&t.plane_crs, &t.wgs84));
    t.from_wgs84.reset(OGRCreateCoordinateTransformation(&t.wgs84, &t.plane_crs));
    if (!t.to_wgs84 || !t.from_wgs84)
        throw Error(fmt::format("PROJ cannot transform between the terrain's CRS ({}) and WGS84",
                                crs_name()));
}

GeographicFrame::~GeographicFrame() = default;
GeographicFrame::GeographicFrame(GeographicFrame&&) noexcept = default;
GeographicFrame& GeographicFrame::operator=(GeographicFrame&&) noexcept = default;

GeographicPoint GeographicFrame::to_geographic(double x, double y) const {
    auto [easting, northing] = apply(plane_to_crs_, x, y);
    double longitude = easting, latitude = northing;
    if (!transforms_->to_wgs84->Transform(1, &longitude, &latitude) || !std::isfinite(latitude) ||
        !std::isfinite(longitude))
        throw Error(fmt::format("PROJ cannot transform the point ({}, {}) of {} to WGS84", x, y,
                                crs_name()));
    return {latitude, longitude};
}

std::array<double, 2> GeographicFrame::to_plane(const GeographicPoint& point) const {
    double easting = point.longitude, northing = point.latitude;
    if (!transforms_->from_wgs84->Transform(1, &easting, &northing) || !std::isfinite(easting) ||
        !std::isfinite(northing))
        throw Error(fmt::format("PROJ cannot transform latitude {}, longitude {} to {}",
                                point.latitude, point.longitude, crs_name()));
    return apply(crs_to_plane_, easting, northing);
}

std::string GeographicFrame::crs_name() const {
    const char* name = transforms_->plane_crs.GetName();
    return name && *name ? name : "unnamed CRS";
}

}  // namespace starling::path_planning
