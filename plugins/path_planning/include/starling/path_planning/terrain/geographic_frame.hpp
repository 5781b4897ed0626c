#pragma once
// Between a cost mode's plane coordinates and WGS84 latitude/longitude, through GDAL/OGR (PROJ).
//
// A mode's plane is affine to a CRS of the terrain (georeference.hpp):
//   - safe mode, the map frame in metres: the metric grid's CRS, shifted by the map origin;
//   - reference mode, 1-based pixels: the raster's own CRS through its geotransform (the pixel
//     (c, r) centre is at fractional pixel position (c - 0.5, r - 0.5)).
// That CRS is then transformed to and from EPSG:4326 by OGR. No projection maths is written here.

#include "starling/path_planning/scenario/scenario.hpp"
#include "starling/path_planning/terrain/terrain.hpp"

#include <array>
#include <memory>
#include <string>

class OGRCoordinateTransformation;

namespace starling::path_planning {

class GeographicFrame {
  public:
    // The plane `mode` uses on `terrain`. Throws starling::Error when the terrain has no place on
    // Earth (a built-in terrain given no origin) or its CRS cannot be transformed to WGS84.
    GeographicFrame(const Terrain& terrain, CostMode mode);
    ~GeographicFrame();
    GeographicFrame(GeographicFrame&&) noexcept;
    GeographicFrame& operator=(GeographicFrame&&) noexcept;

    // Plane (the mode's x, y) -> WGS84. Throws starling::Error when PROJ cannot transform it.
    GeographicPoint to_geographic(double x, double y) const;
    // WGS84 -> plane. Throws starling::Error when PROJ cannot transform it.
    std::array<double, 2> to_plane(const GeographicPoint& point) const;

    // One line naming the plane's CRS, e.g. "GDA94 / MGA zone 48", for messages.
    std::string crs_name() const;

  private:
    std::string crs_wkt_;
    GeoTransform plane_to_crs_{};  // X = g0 + x g1 + y g2, Y = g3 + x g4 + y g5
    GeoTransform crs_to_plane_{};
    struct Transforms;
    std::unique_ptr<Transforms> transforms_;
};

}  // namespace starling::path_planning
