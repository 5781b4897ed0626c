// The DEM loader: raster bytes through GDAL's /vsimem/ into a terrain (both grids, with and
// without a nodata fill), then, for a terrain that loads, a scenario on it and a straight path
// planned across it in both cost modes: every height finite, every cost a number.

#include "fuzz_support.hpp"

#include "starling/path_planning/problem/uav_path_problem.hpp"
#include "starling/path_planning/terrain/terrain.hpp"

#include <cpl_conv.h>
#include <cpl_vsi.h>
#include <fmt/format.h>
#include <gdal_priv.h>

#include <cmath>
#include <vector>

namespace {

using namespace starling;
using namespace starling::path_planning;

void check_terrain(const Terrain& t) {
    STARLING_FUZZ_CHECK(t.columns() >= 2 && t.rows() >= 2);
    STARLING_FUZZ_CHECK(std::isfinite(t.min_height()) && std::isfinite(t.max_height()));
    STARLING_FUZZ_CHECK(t.min_height() <= t.max_height());
    STARLING_FUZZ_CHECK(std::abs(t.min_height()) <= 12000.0f || t.origin().filled > 0);
    for (int k = 0; k <= 16; ++k) {
        const double f = k / 16.0;
        const double h = t.height_at(f * t.width(), (1.0 - f) * t.depth());
        STARLING_FUZZ_CHECK(std::isfinite(h));
        STARLING_FUZZ_CHECK(h >= double(t.min_height()) - 1e-3 &&
                            h <= double(t.max_height()) + 1e-3);
    }
    for (std::size_t level = 0; level < Terrain::block_levels; ++level)
        STARLING_FUZZ_CHECK(t.block_maximum(level, 0.0, 0.0, t.width(), t.depth()) >=
                            t.max_height() - 1e-3f);
}

// A scenario across the terrain's map (10 % to 90 % of it) and a straight path on it.
void plan_across(const std::filesystem::path& dem, const Terrain& t, const char* mode) {
    const bool pixels = std::string(mode) == "reference";
    const double x0 = pixels ? 1.0 + 0.1 * double(t.columns() - 1) : 0.1 * t.width();
    const double x1 = pixels ? 1.0 + 0.9 * double(t.columns() - 1) : 0.9 * t.width();
    const double y0 = pixels ? 1.0 + 0.9 * double(t.rows() - 1) : 0.1 * t.depth();
    const double y1 = pixels ? 1.0 + 0.1 * double(t.rows() - 1) : 0.9 * t.depth();
    const auto scenario = fuzz::scratch_file(
        fmt::format("mode: {}\nunits: {}\nterrain: {{type: dem, file: {}, nodata_height: 0}}\n"
                    "start: [{:.17g}, {:.17g}, 50]\ngoal: [{:.17g}, {:.17g}, 50]\nnodes: 6\n"
                    "altitude: {{min: 20, max: 100}}\nthreats: []\n",
                    mode, pixels ? "pixel" : "metre", dem.string(), x0, y0, x1, y1),
        "dem-scenario.yaml");
    const UavPathProblem problem = make_uav_path_problem(scenario);
    const PathModel& m = problem.model();
    std::vector<double> x;
    for (std::size_t k = 1; k <= m.waypoints(); ++k) {
        const double f = double(k) / double(m.waypoints() + 1);
        x.insert(x.end(), {m.start[0] + f * (m.goal[0] - m.start[0]),
                           m.start[1] + f * (m.goal[1] - m.start[1]), 60.0});
    }
    const double cost = problem.evaluate(x);
    STARLING_FUZZ_CHECK(!std::isnan(cost));
    STARLING_FUZZ_CHECK(!std::isnan(problem.terms(x).fitness));
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    GDALAllRegister();
    CPLSetConfigOption("GDAL_CACHEMAX", "64");
    CPLSetConfigOption("CPL_DEBUG", "OFF");
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const char* name = "/vsimem/starling-fuzz-dem.tif";
    // GDAL reads the bytes in place (no copy, not freed by GDAL).
    VSILFILE* f = VSIFileFromMemBuffer(name, const_cast<GByte*>(data), vsi_l_offset(size), FALSE);
    if (!f) return 0;
    VSIFCloseL(f);
    for (const DemOptions& options :
         {DemOptions{}, DemOptions{DemGrid::metric, 0.0}, DemOptions{DemGrid::reference, -1.0}})
        fuzz::refusals_only([&] { check_terrain(*read_dem_raster(name, options)); });
    VSIUnlink(name);
    // The same bytes as a file a scenario names, planned on in both modes.
    const auto dem = fuzz::scratch_file({reinterpret_cast<const char*>(data), size}, "dem.tif");
    for (const char* mode : {"safe", "reference"})
        fuzz::refusals_only([&] {
            const auto terrain = load_dem(
                dem,
                {std::string(mode) == "reference" ? DemGrid::reference : DemGrid::metric, 0.0});
            plan_across(dem, *terrain, mode);
        });
    return 0;
}
