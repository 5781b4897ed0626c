// Sizes a scenario or a DEM gives are checked before memory is taken: the number of nodes, a
// DEM's pixel count (read from its header, before its pixels), a built-in terrain's grid.

#include "geotiff_writer.hpp"
#include "path_planning_support.hpp"

#include "starling/core/error.hpp"
#include "starling/path_planning/problem/uav_path_problem.hpp"
#include "starling/path_planning/terrain/terrain.hpp"

#include <gdal_priv.h>

using namespace starling;
using namespace starling::path_planning;

TEST_CASE("a path of absurdly many nodes is refused at 'nodes'", "[path_planning][limits]") {
    testing::TemporaryFolder folder;
    const auto file =
        folder.write("many.yaml",
                     "terrain: {type: flat, height: 10, width: 1000, depth: 1000, resolution: 10}\n"
                     "start: [100, 100, 150]\ngoal: [900, 900, 150]\nnodes: 1000000000\n"
                     "altitude: {min: 100, max: 200}\n");
    try {
        make_uav_path_problem(file);
        FAIL("accepted 10^9 nodes");
    } catch (const ConfigError& e) {
        CHECK_THAT(e.what(), Catch::Contains("many.yaml") && Catch::Contains("'nodes'") &&
                                 Catch::Contains("1000000000 nodes") &&
                                 Catch::Contains("at most 100000"));
    }
}

TEST_CASE("a DEM too large to hold is refused from its header, before its pixels are read",
          "[path_planning][limits]") {
    testing::TemporaryFolder folder;
    const auto file = folder.path() / "huge.tif";
    GDALAllRegister();
    GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
    REQUIRE(driver != nullptr);
    // 12000 x 12000 Float32 pixels (576 MB of heights), none written: a sparse file of a few
    // kilobytes.
    const char* options[] = {"SPARSE_OK=TRUE", "TILED=YES", nullptr};
    GDALDataset* d = driver->Create(file.string().c_str(), 12000, 12000, 1, GDT_Float32,
                                    const_cast<char**>(options));
    REQUIRE(d != nullptr);
    double gt[6] = {500000.0, 1.0, 0.0, 4600000.0, 0.0, -1.0};
    d->SetGeoTransform(gt);
    OGRSpatialReference srs;
    srs.SetFromUserInput("EPSG:32633");
    d->SetSpatialRef(&srs);
    GDALClose(d);
    REQUIRE(std::filesystem::file_size(file) < 10'000'000);
    CHECK_THROWS_WITH(load_dem(file), Catch::Contains("huge.tif") &&
                                          Catch::Contains("12000 x 12000") &&
                                          Catch::Contains("at most 1e+08") &&
                                          Catch::Contains("gdal_translate -srcwin"));
}

TEST_CASE("a built-in terrain too fine for memory is refused", "[path_planning][limits]") {
    SyntheticTerrainOptions o;
    o.width = 100000;
    o.depth = 100000;
    o.resolution = 1;
    CHECK_THROWS_WITH(synthetic_terrain(o), Catch::Contains("synthetic terrain") &&
                                                Catch::Contains("coarser resolution"));
}
