// DEMs that lie: all nodata, holes, NaN and infinite heights, one height everywhere, heights
// beyond +-12 km, zero, mirrored, rotated or sheared pixels, several bands. Each is refused with
// a message naming the file, or handled as docs/scenarios.md says (holes filled only when the
// scenario gives terrain.nodata_height, a band chosen only by name).

#include "geotiff_writer.hpp"
#include "path_planning_support.hpp"

#include "starling/core/error.hpp"
#include "starling/path_planning/problem/uav_path_problem.hpp"
#include "starling/path_planning/terrain/terrain.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

using namespace starling;
using namespace starling::path_planning;

using starling::testing::plane;
using starling::testing::projected_spec;
using starling::testing::RasterSpec;
using starling::testing::write_geotiff;

namespace {

std::string error_of(const std::filesystem::path& file, const DemOptions& options = {}) {
    try {
        load_dem(file, options);
    } catch (const Error& e) {
        return e.what();
    }
    FAIL("no error for " << file.string());
    return "";
}

}  // namespace

TEST_CASE("a DEM of nothing but nodata is refused, even with a fill height",
          "[path_planning][dem_checks]") {
    testing::TemporaryFolder folder;
    RasterSpec spec = projected_spec();
    spec.nodata = -9999.0;
    const auto file =
        write_geotiff(folder.path() / "empty.tif", spec, [](int, int) { return -9999.0; });
    for (const DemOptions& options :
         {DemOptions{}, DemOptions{DemGrid::metric, 0.0}, DemOptions{DemGrid::reference, 5.0}}) {
        const std::string e = error_of(file, options);
        CHECK_THAT(e, Catch::Contains("empty.tif") && Catch::Contains("every one of its 200 "
                                                                      "pixels is nodata"));
    }
}

TEST_CASE("nodata holes are refused unless the scenario gives the height to fill them with",
          "[path_planning][dem_checks]") {
    testing::TemporaryFolder folder;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    struct Case {
        const char* name;
        std::optional<double> nodata;
        float hole;
    };
    for (const Case& k : {Case{"declared", -9999.0, -9999.0f}, Case{"nan", std::nullopt, nan},
                          Case{"plus-inf", std::nullopt, inf}, Case{"minus-inf", -1.0, -inf}}) {
        INFO(k.name);
        RasterSpec spec = projected_spec();
        spec.nodata = k.nodata;
        const auto file =
            write_geotiff(folder.path() / (std::string(k.name) + ".tif"), spec, [&](int c, int r) {
                return (c == 4 && r == 6) || (c == 5 && r == 6) ? double(k.hole) : plane(c, r);
            });
        for (const DemGrid grid : {DemGrid::metric, DemGrid::reference}) {
            const std::string e = error_of(file, {grid, std::nullopt});
            CHECK_THAT(e, Catch::Contains(std::string(k.name) + ".tif") &&
                              Catch::Contains("2 of its 200 pixels are nodata") &&
                              Catch::Contains("column 5, row 7") &&
                              Catch::Contains("terrain.nodata_height"));
        }
        const auto filled = load_dem(file, {DemGrid::metric, 42.0});
        CHECK(filled->pixel(4, 6) == 42.0f);
        CHECK(filled->pixel(5, 6) == 42.0f);
        CHECK(filled->pixel(3, 6) == float(plane(3, 6)));
        CHECK(filled->origin().nodata_replaced == 2);
        CHECK(filled->origin().filled == 2);
        CHECK(std::isfinite(filled->min_height()));
    }
}

TEST_CASE("a hole under the start is a scenario error naming the scenario and the DEM",
          "[path_planning][dem_checks]") {
    testing::TemporaryFolder folder;
    RasterSpec spec = projected_spec();
    spec.nodata = -9999.0;
    write_geotiff(folder.path() / "hole.tif", spec,
                  [](int c, int r) { return c == 2 && r == 7 ? -9999.0 : plane(c, r); });
    const std::string body =
        "mode: safe\nstart: [60, 60, 50]\ngoal: [500, 200, 50]\nnodes: 4\n"
        "altitude: {min: 20, max: 100}\nthreats: []\n";
    const auto refused =
        folder.write("refused.yaml", "terrain: {type: dem, file: hole.tif}\n" + body);
    try {
        make_uav_path_problem(refused);
        FAIL("a DEM with a hole was accepted");
    } catch (const ConfigError& e) {
        CHECK_THAT(e.what(), Catch::Contains("refused.yaml") && Catch::Contains("hole.tif") &&
                                 Catch::Contains("nodata"));
    }
    const auto asked = folder.write(
        "asked.yaml", "terrain: {type: dem, file: hole.tif, nodata_height: 90}\n" + body);
    const UavPathProblem p = make_uav_path_problem(asked);
    // Pixel (2, 7) is the start's: x = 2 * 30 = 60, y = (9 - 7) * 30 = 60.
    CHECK(p.model().terrain->height_at(60.0, 60.0) == Approx(90.0));
}

TEST_CASE("heights that are not ground on Earth are refused", "[path_planning][dem_checks]") {
    testing::TemporaryFolder folder;
    for (const double absurd : {12500.0, -12001.0, 3.0e38}) {
        INFO(absurd);
        const auto file =
            write_geotiff(folder.path() / "absurd.tif", projected_spec(),
                          [&](int c, int r) { return c == 7 && r == 1 ? absurd : plane(c, r); });
        CHECK_THAT(error_of(file),
                   Catch::Contains("absurd.tif") && Catch::Contains("column 8, row 2") &&
                       Catch::Contains("beyond +-12 km") && Catch::Contains("-a_nodata"));
    }
    // Everest and the Dead Sea shore are ground.
    const auto real = write_geotiff(folder.path() / "real.tif", projected_spec(),
                                    [](int c, int) { return c == 0 ? 8849.0 : -430.0; });
    CHECK(load_dem(real)->max_height() == 8849.0f);
}

TEST_CASE("a raster of one height everywhere is refused as terrain",
          "[path_planning][dem_checks]") {
    testing::TemporaryFolder folder;
    RasterSpec spec = projected_spec();
    spec.nodata = -1.0;
    const auto zero = write_geotiff(folder.path() / "zero.tif", spec, [](int, int) { return 0.0; });
    CHECK_THAT(error_of(zero), Catch::Contains("zero.tif") &&
                                   Catch::Contains("same height (0 m)") &&
                                   Catch::Contains("type: flat"));
    // One height beside holes is no better.
    const auto one = write_geotiff(folder.path() / "one.tif", spec,
                                   [](int c, int) { return c < 3 ? -1.0 : 55.0; });
    CHECK_THAT(error_of(one, {DemGrid::metric, 0.0}), Catch::Contains("same height (55 m)"));
}

TEST_CASE("zero, non-finite or mirrored pixel sizes are refused, rotated grids are warped",
          "[path_planning][dem_checks]") {
    testing::TemporaryFolder folder;
    const auto with_gt = [&](const char* name, std::array<double, 6> gt) {
        RasterSpec spec = projected_spec();
        spec.geotransform = gt;
        return write_geotiff(folder.path() / name, spec, plane);
    };
    // GeoTIFF drops the CRS of a zero-width pixel; a VRT keeps both as written.
    with_gt("plane.tif", {500000, 30, 0, 4600000, 0, -30});
    const auto zero_x =
        folder.write("zero-x.vrt",
                     "<VRTDataset rasterXSize=\"20\" rasterYSize=\"10\"><SRS>EPSG:32633</SRS>"
                     "<GeoTransform>500000, 0, 0, 4600000, 0, -30</GeoTransform>"
                     "<VRTRasterBand dataType=\"Float32\" band=\"1\"><SimpleSource>"
                     "<SourceFilename relativeToVRT=\"1\">plane.tif</SourceFilename>"
                     "<SourceBand>1</SourceBand></SimpleSource></VRTRasterBand></VRTDataset>\n");
    CHECK_THAT(error_of(zero_x),
               Catch::Contains("zero-x.vrt") && Catch::Contains("pixel size is zero"));
    CHECK_THAT(error_of(with_gt("zero-y.tif", {500000, 30, 0, 4600000, 0, 0}),
                        {DemGrid::reference, std::nullopt}),
               Catch::Contains("zero-y.tif") && Catch::Contains("pixel size is zero"));
    CHECK_THAT(error_of(with_gt("huge-pixel.tif", {500000, 3.5e30, 0, 4600000, 0, -30})),
               Catch::Contains("huge-pixel.tif") && Catch::Contains("between 1 mm and 100 km"));
    CHECK_THAT(error_of(with_gt("thin-pixel.tif", {500000, 30, 0, 4600000, 0, -0.001})),
               Catch::Contains("thin-pixel.tif") && Catch::Contains("1000 times longer"));
    CHECK_THAT(error_of(with_gt("east-west.tif", {500000, -30, 0, 4600000, 0, -30})),
               Catch::Contains("east-west.tif") && Catch::Contains("pixel size is -30 x -30"));
    CHECK_THAT(error_of(with_gt("south-up.tif", {500000, 30, 0, 4600000, 0, 30})),
               Catch::Contains("south-up.tif") && Catch::Contains("north to south"));
    // Rotated by about 10 degrees: safe mode warps it north-up, reference mode refuses it.
    const double a = 10.0 * M_PI / 180.0;
    const auto rotated = with_gt("rotated.tif", {500000, 30 * std::cos(a), 30 * std::sin(a),
                                                 4600000, 30 * std::sin(a), -30 * std::cos(a)});
    const auto warped = load_dem(rotated);
    CHECK(warped->georeference().warped);
    CHECK(warped->metric());
    CHECK(std::isfinite(warped->min_height()));
    CHECK(warped->min_height() >= float(plane(0, 9)) - 1.0f);  // corners: the lowest height
    CHECK_THAT(error_of(rotated, {DemGrid::reference, std::nullopt}),
               Catch::Contains("rotated.tif") && Catch::Contains("rotated or sheared") &&
                   Catch::Contains("mode: safe"));
    const auto sheared = with_gt("sheared.tif", {500000, 30, 5, 4600000, 0, -30});
    CHECK_THAT(error_of(sheared, {DemGrid::reference, std::nullopt}),
               Catch::Contains("sheared.tif") && Catch::Contains("rotated or sheared"));
}

TEST_CASE("several bands: refused unless one is named, then that band is read",
          "[path_planning][dem_checks]") {
    testing::TemporaryFolder folder;
    RasterSpec spec = projected_spec();
    spec.bands = 3;
    spec.band_names = {"slope", "height", ""};
    spec.band_step = 1000.0;  // band b holds plane + 1000 (b - 1)
    const auto file = write_geotiff(folder.path() / "bands.tif", spec, plane);
    CHECK_THAT(error_of(file), Catch::Contains("bands.tif") && Catch::Contains("3 bands") &&
                                   Catch::Contains("2 'height'") &&
                                   Catch::Contains("terrain.band"));
    DemOptions height;
    height.band = "height";
    const auto terrain = load_dem(file, height);
    CHECK(terrain->pixel(3, 4) == float(plane(3, 4) + 1000.0));
    height.grid = DemGrid::reference;
    CHECK(load_dem(file, height)->pixel(3, 4) == float(plane(3, 4) + 1000.0));
    DemOptions absent;
    absent.band = "elevation";
    CHECK_THAT(error_of(file, absent), Catch::Contains("bands.tif") &&
                                           Catch::Contains("no band named 'elevation'") &&
                                           Catch::Contains("1 'slope'"));
    // A named band of a rotated raster is the one warped.
    const double a = 0.2;
    spec.geotransform = {500000,  30 * std::cos(a), 30 * std::sin(a),
                         4600000, 30 * std::sin(a), -30 * std::cos(a)};
    const auto rotated = write_geotiff(folder.path() / "rotated-bands.tif", spec, plane);
    height.grid = DemGrid::metric;
    const auto warped = load_dem(rotated, height);
    CHECK(warped->georeference().warped);
    CHECK(warped->min_height() > 1000.0f);
    // The scenario key picks it.
    const auto scenario = folder.write(
        "bands.yaml",
        "mode: safe\nterrain: {type: dem, file: bands.tif, band: height}\nstart: [60, 60, 50]\n"
        "goal: [500, 200, 50]\nnodes: 4\naltitude: {min: 20, max: 100}\nthreats: []\n");
    CHECK(make_uav_path_problem(scenario).model().terrain->min_height() > 1000.0f);
}

TEST_CASE("a terrain is never built on non-finite heights", "[path_planning][dem_checks]") {
    std::vector<float> heights(9, 1.0f);
    heights[4] = std::numeric_limits<float>::quiet_NaN();
    TerrainOrigin origin;
    origin.description = "test grid";
    CHECK_THROWS_WITH(Terrain(3, 3, heights, 1.0, 1.0, true, {}, origin),
                      Catch::Contains("test grid") && Catch::Contains("column 2, row 2"));
}
