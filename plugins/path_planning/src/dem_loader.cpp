// Reading DEMs with GDAL: checks, warping to a metric grid, nodata and negative values.

#include "starling/error.hpp"
#include "starling/path_planning/terrain.hpp"
#include "terrain_cache.hpp"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_string.h>
#include <gdal_priv.h>
#include <gdal_utils.h>
#include <ogr_spatialref.h>

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>

namespace starling::path_planning {

namespace {

namespace fs = std::filesystem;

void ensure_gdal_registered() {
    static std::once_flag once;
    std::call_once(once, [] { GDALAllRegister(); });
}

// GDAL reports problems through a global handler that prints to stderr; while we read, its
// messages are kept quiet and quoted in our own error instead.
class QuietGdalErrors {
  public:
    QuietGdalErrors() {
        CPLPushErrorHandler(CPLQuietErrorHandler);
        CPLErrorReset();
    }
    ~QuietGdalErrors() { CPLPopErrorHandler(); }
    QuietGdalErrors(const QuietGdalErrors&) = delete;
    QuietGdalErrors& operator=(const QuietGdalErrors&) = delete;
    static std::string last_message() {
        const char* message = CPLGetLastErrorMsg();
        return message && *message ? message : "no message from GDAL";
    }
};

struct DatasetCloser {
    void operator()(GDALDataset* dataset) const { GDALClose(GDALDataset::ToHandle(dataset)); }
};
using Dataset = std::unique_ptr<GDALDataset, DatasetCloser>;

[[noreturn]] void fail(const fs::path& file, const std::string& what) {
    throw Error(fmt::format("DEM '{}': {}", file.string(), what));
}

std::string to_wkt(const OGRSpatialReference& srs) {
    char* text = nullptr;
    const char* options[] = {"FORMAT=WKT2_2019", nullptr};
    srs.exportToWkt(&text, options);
    std::string wkt = text ? text : "";
    CPLFree(text);
    return wkt;
}

bool north_up(const GeoTransform& gt) {
    return gt[2] == 0.0 && gt[4] == 0.0 && gt[1] > 0.0 && gt[5] < 0.0;
}

// Warps `source` in memory onto a north-up grid in `target_wkt`, bilinearly. Pixels outside
// the source's footprint become NaN (then nodata_height).
Dataset warp(GDALDataset& source, const std::string& target_wkt, const fs::path& file) {
    const char* arguments[] = {"-of",        "MEM",      "-t_srs", target_wkt.c_str(),
                               "-r",         "bilinear", "-ot",    "Float32",
                               "-dstnodata", "nan",      nullptr};
    GDALWarpAppOptions* options = GDALWarpAppOptionsNew(const_cast<char**>(arguments), nullptr);
    if (!options) fail(file, "cannot set up the warp: " + QuietGdalErrors::last_message());
    GDALDatasetH handle = GDALDataset::ToHandle(&source);
    int usage_error = 0;
    GDALDatasetH warped = GDALWarp("", nullptr, 1, &handle, options, &usage_error);
    GDALWarpAppOptionsFree(options);
    if (!warped || usage_error)
        fail(file, "cannot warp it to a metric grid: " + QuietGdalErrors::last_message());
    return Dataset(GDALDataset::FromHandle(warped));
}

struct Heights {
    std::vector<float> values;
    std::size_t nodata = 0;
    std::size_t negative = 0;
};

Heights read_band(GDALDataset& dataset, const DemOptions& options, const fs::path& file) {
    GDALRasterBand* band = dataset.GetRasterBand(1);
    const auto columns = std::size_t(dataset.GetRasterXSize());
    const auto rows = std::size_t(dataset.GetRasterYSize());
    Heights h;
    h.values.resize(columns * rows);
    if (band->RasterIO(GF_Read, 0, 0, int(columns), int(rows), h.values.data(), int(columns),
                       int(rows), GDT_Float32, 0, 0, nullptr) != CE_None)
        fail(file, "cannot read its pixels: " + QuietGdalErrors::last_message());
    int has_nodata = 0;
    const double nodata = band->GetNoDataValue(&has_nodata);
    const float nodata_value = float(nodata);
    const bool nodata_is_nan = has_nodata && std::isnan(nodata);
    const auto replacement = float(options.nodata_height);
    for (float& v : h.values) {
        if (!std::isfinite(v) || (has_nodata && !nodata_is_nan && v == nodata_value)) {
            v = replacement;
            ++h.nodata;
        }
        if (options.grid == DemGrid::reference && v < 0.0f) {
            // The public code's CreateModel: H(H < 0) = 0.
            v = 0.0f;
            ++h.negative;
        }
    }
    return h;
}

std::shared_ptr<const Terrain> read_dem(const fs::path& file, const DemOptions& options) {
    ensure_gdal_registered();
    QuietGdalErrors quiet;
    Dataset dataset(GDALDataset::Open(file.string().c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    if (!dataset) fail(file, "cannot be read as a raster: " + QuietGdalErrors::last_message());
    if (dataset->GetRasterCount() != 1)
        fail(file, fmt::format("has {} bands; a DEM must have exactly one (heights)",
                               dataset->GetRasterCount()));
    const OGRSpatialReference* srs = dataset->GetSpatialRef();
    if (!srs || srs->IsEmpty())
        fail(file,
             "has no coordinate reference system (CRS), so its pixel size and place are unknown; "
             "assign one (e.g. gdal_edit.py -a_srs EPSG:XXXX)");
    GeoTransform gt{};
    if (dataset->GetGeoTransform(gt.data()) != CE_None)
        fail(file, "has no geotransform (pixel size and position)");
    const bool geographic = srs->IsGeographic();
    if (!geographic && !srs->IsProjected())
        fail(file, "its CRS is neither projected nor geographic");
    if (!geographic) {
        const char* unit_name = nullptr;
        const double unit = srs->GetLinearUnits(&unit_name);
        if (std::abs(unit - 1.0) > 1e-12)
            fail(file, fmt::format("its projected CRS is in '{}', not metres; reproject it to a "
                                   "metric CRS (e.g. gdalwarp -t_srs EPSG:XXXX)",
                                   unit_name ? unit_name : "?"));
    }

    Georeference geo;
    geo.source_file = fs::absolute(file).lexically_normal().string();
    geo.source_crs_wkt = to_wkt(*srs);
    geo.source_geotransform = gt;
    geo.source_geographic = geographic;

    TerrainOrigin origin;
    origin.kind = TerrainKind::dem;
    origin.file = geo.source_file;

    Dataset warped;
    GDALDataset* grid = dataset.get();
    bool metric = !geographic && north_up(gt);
    if (options.grid == DemGrid::metric && !metric) {
        std::string target = geo.source_crs_wkt;
        if (geographic) {
            const double cx = double(dataset->GetRasterXSize()) / 2.0;
            const double cy = double(dataset->GetRasterYSize()) / 2.0;
            // Geographic rasters hold longitude along X and latitude along Y.
            const GeographicPoint centre{gt[3] + cx * gt[4] + cy * gt[5],
                                         gt[0] + cx * gt[1] + cy * gt[2]};
            OGRSpatialReference geographic_crs;
            geographic_crs.CopyGeogCSFrom(srs);
            target = local_transverse_mercator_wkt(centre, to_wkt(geographic_crs));
        }
        warped = warp(*dataset, target, file);
        grid = warped.get();
        grid->GetGeoTransform(gt.data());
        if (!north_up(gt)) fail(file, "the warped grid is not north-up (GDAL)");
        metric = true;
        geo.warped = true;
        geo.crs_wkt = target;
    } else if (metric) {
        geo.crs_wkt = geo.source_crs_wkt;
    }

    const auto columns = std::size_t(grid->GetRasterXSize());
    const auto rows = std::size_t(grid->GetRasterYSize());
    Heights heights = read_band(*grid, options, file);
    origin.nodata_replaced = heights.nodata;
    origin.negative_replaced = heights.negative;
    const double spacing_x = metric ? gt[1] : std::hypot(gt[1], gt[4]);
    const double spacing_y = metric ? -gt[5] : std::hypot(gt[2], gt[5]);
    if (metric) {
        geo.geotransform = gt;
        geo.origin_easting = gt[0] + 0.5 * gt[1];
        geo.origin_northing = gt[3] + (double(rows) - 0.5) * gt[5];
    }
    origin.description =
        fmt::format("DEM {} ({} x {} pixels of {:.6g}{}{})", file.filename().string(), columns,
                    rows, spacing_x, metric ? " m" : " degrees", geo.warped ? ", warped" : "");
    if (columns < 2 || rows < 2)
        fail(file, fmt::format("has {} x {} pixels; a DEM needs at least 2 x 2", columns, rows));
    return std::make_shared<const Terrain>(columns, rows, std::move(heights.values), spacing_x,
                                           spacing_y, metric, std::move(geo), std::move(origin));
}

}  // namespace

std::shared_ptr<const Terrain> load_dem(const std::filesystem::path& file,
                                        const DemOptions& options) {
    std::error_code ec;
    if (!fs::exists(file, ec)) fail(file, "file not found");
    if (fs::is_directory(file, ec)) fail(file, "is a directory, not a raster file");
    const auto canonical = fs::canonical(file, ec);
    const auto stamp = fs::last_write_time(file, ec).time_since_epoch().count();
    const std::string key = fmt::format("dem|{}|{}|{}|{}", (ec ? file : canonical).string(), stamp,
                                        options.grid == DemGrid::metric ? "metric" : "reference",
                                        options.nodata_height);
    return detail::cached_terrain(key, [&] { return read_dem(file, options); });
}

}  // namespace starling::path_planning
