#pragma once
// Where a terrain lies on Earth, kept so that positions can be exported (missions, KML) and
// imported (latitude/longitude) on top of the planner.
//
// The planner works in a local *map frame*: x east, y north, in metres, with (0, 0) at the centre
// of the south-west pixel of the metric height grid. A map point (x, y) has the coordinates
//   easting  = origin_easting  + x
//   northing = origin_northing + y
// in the projected CRS `crs_wkt` (metres). To reach WGS84 latitude/longitude, transform those
// with GDAL/OGR from `crs_wkt` to EPSG:4326 (see docs/cost-model.md, "Terrain").
//
// Reference mode uses *pixel units* instead (the public code's): x is the 1-based column and y
// the 1-based row of the raster as stored, row 1 the northern one. On a north-up grid of square
// pixels of size s with R rows the two frames are related by
//   x_map = (x_px - 1) s,   y_map = (R - y_px) s.

#include <array>
#include <optional>
#include <string>

namespace starling::path_planning {

// GDAL's affine geotransform: a pixel corner (col, row) lies at
//   X = gt[0] + col gt[1] + row gt[2],   Y = gt[3] + col gt[4] + row gt[5].
using GeoTransform = std::array<double, 6>;

struct GeographicPoint {
    double latitude = 0.0;   // degrees, north positive
    double longitude = 0.0;  // degrees, east positive
};

struct Georeference {
    // The projected CRS (metres) of the metric grid, as WKT. Empty when the terrain has no place
    // on Earth (a synthetic or flat terrain given no origin).
    std::string crs_wkt;
    // The metric grid's geotransform in crs_wkt: north-up (gt[2] = gt[4] = 0, gt[5] < 0).
    GeoTransform geotransform{0, 1, 0, 0, 0, -1};
    // CRS coordinates of the map frame's (0, 0): the centre of the south-west pixel.
    double origin_easting = 0.0;
    double origin_northing = 0.0;
    // For built-in terrain placed on Earth: the latitude/longitude the user gave for map (0, 0).
    std::optional<GeographicPoint> geographic_origin;

    // Where the heights came from. For a DEM: the file, its own CRS and geotransform. They differ
    // from the above when the DEM was warped (a geographic CRS in degrees, or a rotated grid).
    std::string source_file;
    std::string source_crs_wkt;
    GeoTransform source_geotransform{0, 1, 0, 0, 0, -1};
    bool source_geographic = false;
    bool warped = false;

    bool located() const { return !crs_wkt.empty(); }
    // Map frame (metres) -> coordinates in crs_wkt.
    std::array<double, 2> map_to_crs(double x, double y) const {
        return {origin_easting + x, origin_northing + y};
    }
    // Coordinates in crs_wkt -> map frame (metres).
    std::array<double, 2> crs_to_map(double easting, double northing) const {
        return {easting - origin_easting, northing - origin_northing};
    }
};

// WKT of a local transverse Mercator projection (scale 1, no false origin) centred on `centre`,
// on the datum of `geographic_wkt` (WGS84 when empty). Distances within a few tens of kilometres
// of the centre are true to better than 1e-5.
std::string local_transverse_mercator_wkt(const GeographicPoint& centre,
                                          const std::string& geographic_wkt = "");

}  // namespace starling::path_planning
