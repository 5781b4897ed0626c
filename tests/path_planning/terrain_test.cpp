// Terrain: GeoTIFFs made here with GDAL (projected and geographic), their errors, built-in
// terrain.

#include "geotiff_writer.hpp"
#include "path_planning_support.hpp"

#include "starling/core/error.hpp"
#include "starling/core/random.hpp"
#include "starling/path_planning/terrain/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <utility>
#include <vector>

using namespace starling;
using namespace starling::path_planning;

using starling::testing::plane;
using starling::testing::projected_spec;
using starling::testing::RasterSpec;
using starling::testing::write_geotiff;

TEST_CASE("a projected GeoTIFF loads in metres with bilinear heights", "[path_planning][terrain]") {
    testing::TemporaryFolder folder;
    const auto file = write_geotiff(folder.path() / "projected.tif", projected_spec(), plane);
    const auto terrain = load_dem(file);
    CHECK(terrain->columns() == 20);
    CHECK(terrain->rows() == 10);
    CHECK(terrain->metric());
    CHECK(terrain->spacing_x() == 30.0);
    CHECK(terrain->spacing_y() == 30.0);
    CHECK(terrain->width() == 19 * 30.0);
    CHECK(terrain->depth() == 9 * 30.0);
    const Georeference& geo = terrain->georeference();
    CHECK(geo.located());
    CHECK_FALSE(geo.warped);
    // Map (0, 0) is the centre of the south-west pixel.
    CHECK(geo.origin_easting == 500015.0);
    CHECK(geo.origin_northing == 4600000.0 - 9.5 * 30.0);
    CHECK(geo.map_to_crs(30.0, 60.0)[0] == 500045.0);

    // Pixel centres: column c is at x = 30 c; row r (0 = north) at y = 30 (9 - r).
    CHECK(terrain->height_at(0.0, 270.0) == Approx(plane(0, 0)));
    CHECK(terrain->height_at(30.0 * 5, 30.0 * (9 - 4)) == Approx(plane(5, 4)));
    // Between pixel centres, the plane again (bilinear is exact on planes).
    CHECK(terrain->height_at(100.0, 100.0) ==
          Approx(100.0 + 2.0 * 100.0 / 30 - 3.0 * (9 - 100.0 / 30)));
    CHECK(terrain->height_at(570.0, 0.0) == Approx(plane(19, 9)));
    // Reference lookup: 1-based pixels, nearest, halves away from zero.
    float h = 0;
    REQUIRE(terrain->nearest_pixel(1.0, 1.0, h));
    CHECK(h == float(plane(0, 0)));
    REQUIRE(terrain->nearest_pixel(2.5, 1.49, h));  // round(2.5) = 3
    CHECK(h == float(plane(2, 0)));
    CHECK_FALSE(terrain->nearest_pixel(20.5, 1.0, h));  // round(20.5) = 21 > 20 columns
    CHECK_FALSE(terrain->nearest_pixel(0.49, 1.0, h));
}

TEST_CASE("nodata and negative heights are handled as documented", "[path_planning][terrain]") {
    testing::TemporaryFolder folder;
    RasterSpec spec = projected_spec();
    spec.nodata = -9999.0;
    const auto file = write_geotiff(folder.path() / "holes.tif", spec, [](int c, int r) {
        if (c == 3 && r == 2) return -9999.0;  // nodata
        if (c == 4 && r == 2) return -5.0;     // below sea level
        return 50.0;
    });
    const auto metric = load_dem(file, {DemGrid::metric, 7.0});
    CHECK(metric->pixel(3, 2) == 7.0f);   // nodata -> nodata_height
    CHECK(metric->pixel(4, 2) == -5.0f);  // kept: land below sea level exists
    CHECK(metric->origin().nodata_replaced == 1);
    const auto reference = load_dem(file, {DemGrid::reference, 0.0});
    CHECK(reference->pixel(3, 2) == 0.0f);
    CHECK(reference->pixel(4, 2) == 0.0f);  // the public code's H(H < 0) = 0
    CHECK(reference->origin().negative_replaced == 1);
}

TEST_CASE("a geographic GeoTIFF is warped to a local metric grid, never read as metres",
          "[path_planning][terrain]") {
    testing::TemporaryFolder folder;
    RasterSpec spec;
    spec.columns = 40;
    spec.rows = 40;
    spec.epsg_crs = "EPSG:4326";
    const double lon0 = 151.19, lat0 = -33.87, step = 0.0005;  // about 46 m x 55 m pixels
    spec.geotransform = {lon0, step, 0.0, lat0, 0.0, -step};
    const auto file = write_geotiff(folder.path() / "geographic.tif", spec,
                                    [](int c, int r) { return 20.0 + c + 0.5 * r; });
    const auto terrain = load_dem(file);
    REQUIRE(terrain->metric());
    const Georeference& geo = terrain->georeference();
    CHECK(geo.warped);
    CHECK(geo.source_geographic);
    CHECK(geo.located());
    // 40 pixels of 0.0005 degrees: about 1850 m east-west and 2220 m north-south at 33.9 S.
    const double east_west = 40 * step * 111320.0 * std::cos((lat0 - 0.01) * M_PI / 180.0);
    const double north_south = 40 * step * 110900.0;
    CHECK(terrain->width() == Approx(east_west).epsilon(0.05));
    CHECK(terrain->depth() == Approx(north_south).epsilon(0.05));
    CHECK(terrain->spacing_x() > 30.0);
    // The centre keeps its height (heights are interpolated, not rescaled).
    CHECK(terrain->height_at(terrain->width() / 2, terrain->depth() / 2) ==
          Approx(20.0 + 19.5 + 0.5 * 19.5).margin(1.5));
    // Reference mode reads the raster as stored, in degrees: it is not metric.
    const auto stored = load_dem(file, {DemGrid::reference, 0.0});
    CHECK_FALSE(stored->metric());
    CHECK(stored->columns() == 40);
}

TEST_CASE("unusable DEM files are clear errors naming the file", "[path_planning][terrain]") {
    testing::TemporaryFolder folder;
    SECTION("missing") {
        const auto file = folder.path() / "absent.tif";
        CHECK_THROWS_WITH(load_dem(file),
                          Catch::Contains("absent.tif") && Catch::Contains("file not found"));
    }
    SECTION("corrupt") {
        const auto file = folder.write("corrupt.tif", "this is not a GeoTIFF at all");
        CHECK_THROWS_WITH(load_dem(file), Catch::Contains("corrupt.tif") &&
                                              Catch::Contains("cannot be read as a raster"));
    }
    SECTION("multi-band") {
        RasterSpec spec = projected_spec();
        spec.bands = 2;
        const auto file = write_geotiff(folder.path() / "two-bands.tif", spec, plane);
        CHECK_THROWS_WITH(load_dem(file),
                          Catch::Contains("two-bands.tif") && Catch::Contains("2 bands"));
    }
    SECTION("no CRS") {
        RasterSpec spec = projected_spec();
        spec.epsg_crs.clear();
        const auto file = write_geotiff(folder.path() / "no-crs.tif", spec, plane);
        CHECK_THROWS_WITH(load_dem(file), Catch::Contains("no-crs.tif") &&
                                              Catch::Contains("no coordinate reference system"));
    }
    SECTION("projected in feet") {
        RasterSpec spec = projected_spec();
        spec.epsg_crs = "EPSG:2227";  // California zone 3, US survey feet
        spec.geotransform = {6000000.0, 100.0, 0.0, 2100000.0, 0.0, -100.0};
        const auto file = write_geotiff(folder.path() / "feet.tif", spec, plane);
        CHECK_THROWS_WITH(load_dem(file),
                          Catch::Contains("feet.tif") && Catch::Contains("not metres"));
    }
}

TEST_CASE("synthetic terrain is deterministic from its seed, with realistic relief",
          "[path_planning][terrain]") {
    SyntheticTerrainOptions o;
    o.width = 2000;
    o.depth = 1500;
    o.resolution = 20;
    o.seed = 11;
    const auto a = synthetic_terrain(o);
    SyntheticTerrainOptions copy = o;
    const auto b = synthetic_terrain(copy);
    o.seed = 12;
    const auto c = synthetic_terrain(o);
    REQUIRE(a->columns() == 101);
    REQUIRE(a->rows() == 76);
    CHECK(std::equal(a->data(), a->data() + 101 * 76, b->data()));
    CHECK_FALSE(std::equal(a->data(), a->data() + 101 * 76, c->data()));
    CHECK(a->min_height() == Approx(20.0f));
    CHECK(a->max_height() == Approx(320.0f));
    // Hills and valleys, not noise: neighbouring pixels differ by far less than the relief.
    double steepest = 0.0;
    for (std::size_t r = 0; r < a->rows(); ++r)
        for (std::size_t col = 0; col + 1 < a->columns(); ++col)
            steepest =
                std::max(steepest, double(std::abs(a->pixel(col + 1, r) - a->pixel(col, r))));
    CHECK(steepest < 60.0);  // under 72 degrees over 20 m
    CHECK(steepest > 1.0);
    CHECK_FALSE(a->georeference().located());
}

TEST_CASE("flat terrain, optionally placed on Earth", "[path_planning][terrain]") {
    FlatTerrainOptions o;
    o.height = 12.5;
    o.width = 1000;
    o.depth = 500;
    o.resolution = 10;
    const auto plain = flat_terrain(o);
    CHECK(plain->height_at(123.0, 456.0) == 12.5);
    CHECK_FALSE(plain->georeference().located());
    o.origin = GeographicPoint{-33.87643, 151.191778};
    const auto placed = flat_terrain(o);
    const Georeference& geo = placed->georeference();
    REQUIRE(geo.located());
    REQUIRE(geo.geographic_origin);
    CHECK(geo.geographic_origin->latitude == -33.87643);
    CHECK(geo.origin_easting == 0.0);
    // The CRS is a transverse Mercator centred on the origin: GDAL reads it back.
    OGRSpatialReference srs;
    REQUIRE(srs.importFromWkt(geo.crs_wkt.c_str()) == OGRERR_NONE);
    CHECK(srs.IsProjected());
    CHECK(srs.GetProjParm(SRS_PP_CENTRAL_MERIDIAN) == Approx(151.191778));
    CHECK(srs.GetProjParm(SRS_PP_LATITUDE_OF_ORIGIN) == Approx(-33.87643));
    o.origin = GeographicPoint{95.0, 0.0};
    CHECK_THROWS_AS(flat_terrain(o), Error);
}

TEST_CASE("each block maximum is the highest corner of the block's cells",
          "[path_planning][terrain]") {
    // Grid sizes on, just past and short of block boundaries (8 and 64 pixels), brute force.
    std::uint64_t seed = 1;
    for (const auto& [columns, rows] : std::vector<std::pair<std::size_t, std::size_t>>{
             {2, 2}, {9, 9}, {10, 17}, {65, 66}, {130, 57}, {200, 129}}) {
        starling::Random random(seed++);
        std::vector<float> heights(columns * rows);
        for (float& h : heights)
            h = float(random.uniform(-50.0, 500.0));
        const Terrain t(columns, rows, heights, 5.0, 5.0, true, Georeference{}, TerrainOrigin{});
        std::size_t wrong = 0;
        for (std::size_t level = 0; level < Terrain::block_levels; ++level) {
            const std::size_t b = Terrain::block_pixels(level);
            REQUIRE(t.block_columns(level) == (columns - 2) / b + 1);
            REQUIRE(t.block_rows(level) == (rows - 2) / b + 1);
            for (std::size_t br = 0; br < t.block_rows(level); ++br)
                for (std::size_t bc = 0; bc < t.block_columns(level); ++bc) {
                    float highest = -std::numeric_limits<float>::infinity();
                    for (std::size_t r = br * b; r <= std::min(br * b + b, rows - 1); ++r)
                        for (std::size_t c = bc * b; c <= std::min(bc * b + b, columns - 1); ++c)
                            highest = std::max(highest, heights[r * columns + c]);
                    wrong += t.block(level, bc, br) != highest;
                }
        }
        INFO(columns << " x " << rows);
        CHECK(wrong == 0);
    }
}
