#pragma once
// Fixtures of the geographic and mission tests: small DEMs placed on Earth, scenarios given in
// latitude/longitude, and an independent reading of the DEM's height at a latitude/longitude
// (OGR and the raster's own geotransform, none of starling's code).

#include "geotiff_writer.hpp"
#include "path_planning_support.hpp"

#include "starling/path_planning/problem/uav_path_problem.hpp"

#include <fmt/format.h>

#include <array>
#include <memory>
#include <string>

namespace starling::testing {

// Heights of the fixture DEMs: a tilted plane in pixel coordinates (c, r of pixel centres),
// which every bilinear interpolation reproduces, so that the expected height anywhere is known.
struct PlaneHeights {
    double base = 50.0;
    double per_column = 0.5;
    double per_row = 0.25;
    double operator()(double c, double r) const { return base + per_column * c + per_row * r; }
};

struct FixtureDem {
    std::string name;
    RasterSpec spec;
    PlaneHeights heights;
};

// WGS 84 / UTM zone 48S near Christmas Island: 10 m pixels, 120 x 100.
inline FixtureDem projected_dem() {
    FixtureDem d;
    d.name = "projected";
    d.spec.columns = 120;
    d.spec.rows = 100;
    d.spec.epsg_crs = "EPSG:32748";
    d.spec.geotransform = {570000.0, 10.0, 0.0, 8840000.0, 0.0, -10.0};
    d.heights = {50.0, 0.5, 0.25};
    return d;
}

// WGS84 latitude/longitude (degrees): 0.0001 degree pixels (about 11 m), 110 x 100.
inline FixtureDem geographic_dem() {
    FixtureDem d;
    d.name = "geographic";
    d.spec.columns = 110;
    d.spec.rows = 100;
    d.spec.epsg_crs = "EPSG:4326";
    d.spec.geotransform = {105.60, 0.0001, 0.0, -10.48, 0.0, -0.0001};
    d.heights = {30.0, 0.4, 0.3};
    return d;
}

inline std::filesystem::path write_fixture_dem(const std::filesystem::path& folder,
                                               const FixtureDem& dem) {
    const PlaneHeights h = dem.heights;
    return write_geotiff(folder / (dem.name + ".tif"), dem.spec,
                         [h](int c, int r) { return h(double(c), double(r)); });
}

// Between WGS84 and a DEM's own CRS and fractional pixel position (0, 0 the top-left corner),
// with OGR only.
class DemLocator {
  public:
    explicit DemLocator(const FixtureDem& dem) : dem_(dem) {
        REQUIRE(crs_.SetFromUserInput(dem.spec.epsg_crs.c_str()) == OGRERR_NONE);
        REQUIRE(wgs84_.importFromEPSG(4326) == OGRERR_NONE);
        crs_.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        wgs84_.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
        to_crs_.reset(OGRCreateCoordinateTransformation(&wgs84_, &crs_));
        to_wgs84_.reset(OGRCreateCoordinateTransformation(&crs_, &wgs84_));
        REQUIRE(to_crs_);
        REQUIRE(to_wgs84_);
    }
    // Fractional pixel position of a latitude/longitude.
    std::array<double, 2> pixel_of(double latitude, double longitude) const {
        double x = longitude, y = latitude;
        REQUIRE(to_crs_->Transform(1, &x, &y));
        const auto& g = dem_.spec.geotransform;
        return {(x - g[0]) / g[1], (y - g[3]) / g[5]};
    }
    // Latitude/longitude of a fractional pixel position.
    std::array<double, 2> latitude_longitude_of(double column, double row) const {
        const auto& g = dem_.spec.geotransform;
        double x = g[0] + column * g[1], y = g[3] + row * g[5];
        REQUIRE(to_wgs84_->Transform(1, &x, &y));
        return {y, x};
    }
    // The DEM's height at a latitude/longitude (pixel centres at half-integer positions).
    double height_at(double latitude, double longitude) const {
        const auto p = pixel_of(latitude, longitude);
        return dem_.heights(p[0] - 0.5, p[1] - 0.5);
    }

  private:
    struct Deleter {
        void operator()(OGRCoordinateTransformation* t) const {
            OGRCoordinateTransformation::DestroyCT(t);
        }
    };
    FixtureDem dem_;
    OGRSpatialReference crs_, wgs84_;
    std::unique_ptr<OGRCoordinateTransformation, Deleter> to_crs_, to_wgs84_;
};

// A scenario on `dem_file` (reference mode: radius in pixels) with start, goal and one threat in
// latitude/longitude.
inline std::string geographic_scenario(const std::filesystem::path& dem_file,
                                       const std::array<double, 2>& start,
                                       const std::array<double, 2>& goal,
                                       const std::array<double, 2>& threat,
                                       const std::string& mode = "safe") {
    return fmt::format(
        "mode: {}\n{}terrain: {{type: dem, file: '{}'}}\n"
        "start: {{latitude: {:.10f}, longitude: {:.10f}, height: 120}}\n"
        "goal: {{latitude: {:.10f}, longitude: {:.10f}, height: 140}}\n"
        "nodes: 6\naltitude: {{min: 100, max: 200}}\n"
        "threats:\n  - {{latitude: {:.10f}, longitude: {:.10f}, radius: {}, height: 60}}\n",
        mode, mode == "reference" ? "units: pixel\n" : "", dem_file.string(), start[0], start[1],
        goal[0], goal[1], threat[0], threat[1], mode == "reference" ? 3 : 40);
}

// The decision vector of a path through the straight line from start to goal, at `agl`.
inline std::vector<double> straight_decision(const path_planning::PathModel& m, double agl) {
    std::vector<double> x;
    const std::size_t n = m.waypoints();
    for (std::size_t i = 1; i <= n; ++i) {
        const double t = double(i) / double(n + 1);
        x.push_back(m.start[0] + t * (m.goal[0] - m.start[0]));
        x.push_back(m.start[1] + t * (m.goal[1] - m.start[1]));
        x.push_back(agl + 5.0 * double(i));
    }
    return x;
}

}  // namespace starling::testing
