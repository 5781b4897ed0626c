// Reading DEMs with GDAL: checks (bands, geotransform, nodata, heights, size), warping to a
// metric grid, nodata and negative values.

#include "gdal_support.hpp"
#include "starling/core/error.hpp"
#include "starling/path_planning/terrain/terrain.hpp"
#include "terrain_cache.hpp"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_string.h>
#include <gdal_priv.h>
#include <gdal_utils.h>
#include <ogr_spatialref.h>

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>

namespace starling::path_planning {

namespace {

namespace fs = std::filesystem;

using detail::Dataset;
using detail::ensure_gdal_registered;
using detail::QuietGdalErrors;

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

// A DEM may hold at most this many pixels: its heights are read whole, then copied into the
// terrain (and, when warped, once more), so a raster beyond it is refused before any is read.
constexpr double max_dem_pixels = 100e6;
// Heights beyond this, in metres, are not ground on Earth (Everest 8849 m, the Challenger Deep
// -10935 m): an undeclared nodata marker or a file in other units.
constexpr double max_abs_height = 12000.0;

std::string band_name(GDALRasterBand& band) {
    const char* d = band.GetDescription();
    return d ? d : "";
}

std::string band_names(GDALDataset& dataset) {
    std::string names;
    for (int b = 1; b <= dataset.GetRasterCount(); ++b)
        names +=
            fmt::format("{}{} '{}'", b == 1 ? "" : ", ", b, band_name(*dataset.GetRasterBand(b)));
    return names;
}

// The band of heights: the only one, or the one the scenario names (terrain.band); never a
// guess among several.
int choose_band(GDALDataset& dataset, const DemOptions& options, const fs::path& file) {
    const int count = dataset.GetRasterCount();
    if (count < 1) fail(file, "has no raster band");
    if (options.band.empty()) {
        if (count != 1)
            fail(file, fmt::format("has {} bands ({}); a DEM must have exactly one (heights), or "
                                   "name the band of heights with the scenario's terrain.band",
                                   count, band_names(dataset)));
        return 1;
    }
    int found = 0;
    for (int b = 1; b <= count; ++b)
        if (band_name(*dataset.GetRasterBand(b)) == options.band) {
            if (found)
                fail(file, fmt::format("has more than one band named '{}' (bands: {})",
                                       options.band, band_names(dataset)));
            found = b;
        }
    if (!found)
        fail(file, fmt::format("has no band named '{}' (terrain.band); its bands are: {}",
                               options.band, band_names(dataset)));
    return found;
}

// A pixel size and orientation GDAL can place: finite, non-zero, not mirrored. A rotated or
// sheared grid is warped in metric mode; reference mode reads pixels as stored, so refuses it.
void check_geotransform(const GeoTransform& gt, const DemOptions& options, const fs::path& file) {
    for (double v : gt)
        if (!std::isfinite(v))
            fail(file, fmt::format("its geotransform holds a non-finite number ({}, {}, {}, {}, "
                                   "{}, {})",
                                   gt[0], gt[1], gt[2], gt[3], gt[4], gt[5]));
    const double determinant = gt[1] * gt[5] - gt[2] * gt[4];
    if (gt[1] == 0.0 || gt[5] == 0.0 || determinant == 0.0)
        fail(file, fmt::format("its pixel size is zero (geotransform {}, {}, {}, {}, {}, {}); "
                               "the file's georeferencing is broken",
                               gt[0], gt[1], gt[2], gt[3], gt[4], gt[5]));
    if (gt[1] < 0.0 || gt[5] > 0.0)
        fail(file, fmt::format("its pixel size is {} x {}: a DEM's pixel width must be positive "
                               "(columns west to east) and its height negative (rows north to "
                               "south); rewrite it north-up with gdalwarp",
                               gt[1], gt[5]));
    const bool rotated = gt[2] != 0.0 || gt[4] != 0.0;
    if (rotated && options.grid == DemGrid::reference)
        fail(file, fmt::format("its grid is rotated or sheared (geotransform terms {} and {}); "
                               "reference mode reads pixels as stored and needs a north-up "
                               "grid: rewrite it with gdalwarp, or use mode: safe (which "
                               "warps it)",
                               gt[2], gt[4]));
}

// The source's heights, checked: nodata (the band's value, NaN, +-inf) counted and located,
// every other height within +-12 km, not all the same.
struct SourceHeights {
    std::vector<float> values;  // NaN where nodata
    std::size_t nodata = 0;
    std::size_t first_nodata = 0;
    float lowest = 0.0f;
};

SourceHeights read_source(GDALDataset& dataset, int band_index, const fs::path& file) {
    GDALRasterBand* band = dataset.GetRasterBand(band_index);
    const auto columns = std::size_t(dataset.GetRasterXSize());
    const auto rows = std::size_t(dataset.GetRasterYSize());
    if (columns < 2 || rows < 2)
        fail(file, fmt::format("has {} x {} pixels; a DEM needs at least 2 x 2", columns, rows));
    if (double(columns) * double(rows) > max_dem_pixels)
        fail(file, fmt::format("has {} x {} = {:.4g} pixels; at most {:.4g} are read (about {} "
                               "MB of heights each copy); crop it (gdal_translate -srcwin) or "
                               "coarsen it (gdalwarp -tr)",
                               columns, rows, double(columns) * double(rows), max_dem_pixels,
                               std::size_t(max_dem_pixels * 4 / 1e6)));
    SourceHeights h;
    h.values.resize(columns * rows);
    if (band->RasterIO(GF_Read, 0, 0, int(columns), int(rows), h.values.data(), int(columns),
                       int(rows), GDT_Float32, 0, 0, nullptr) != CE_None)
        fail(file, "cannot read its pixels: " + QuietGdalErrors::last_message());
    int has_nodata = 0;
    const double nodata = band->GetNoDataValue(&has_nodata);
    const float nodata_value = float(nodata);
    const bool compare = has_nodata && !std::isnan(nodata);
    float lowest = std::numeric_limits<float>::infinity();
    float highest = -lowest;
    for (std::size_t i = 0; i < h.values.size(); ++i) {
        float& v = h.values[i];
        if (!std::isfinite(v) || (compare && v == nodata_value)) {
            if (h.nodata++ == 0) h.first_nodata = i;
            v = std::numeric_limits<float>::quiet_NaN();
            continue;
        }
        if (std::abs(double(v)) > max_abs_height)
            fail(file, fmt::format("pixel (column {}, row {}) has height {:g} m, beyond +-12 km "
                                   "of sea level: a nodata marker the file does not declare "
                                   "(declare it with gdal_edit.py -a_nodata VALUE) or heights "
                                   "not in metres",
                                   i % columns + 1, i / columns + 1, v));
        lowest = std::min(lowest, v);
        highest = std::max(highest, v);
    }
    if (h.nodata == h.values.size())
        fail(file, fmt::format("every one of its {} pixels is nodata (the band's nodata value{}, "
                               "NaN or infinite): there is no ground to plan on",
                               h.values.size(), has_nodata ? fmt::format(" {:g}", nodata) : ""));
    if (lowest == highest)
        fail(file, fmt::format("every valid pixel has the same height ({:g} m): an empty or "
                               "failed export rather than terrain; for flat ground use a "
                               "terrain of type: flat",
                               lowest));
    h.lowest = lowest;
    return h;
}

[[noreturn]] void refuse_holes(const SourceHeights& h, std::size_t columns, const fs::path& file) {
    fail(file, fmt::format("{} of its {} pixels are nodata (holes; the first at column {}, row "
                           "{}); starling does not invent ground: fill them with "
                           "gdal_fillnodata.py, or set the scenario's terrain.nodata_height to "
                           "the height they should have (e.g. 0 for sea around an island)",
                           h.nodata, h.values.size(), h.first_nodata % columns + 1,
                           h.first_nodata / columns + 1));
}

// A single-band copy (a virtual dataset) of `band_index`, for GDALWarp to read.
Dataset single_band(GDALDataset& source, int band_index, const fs::path& file) {
    const std::string band = std::to_string(band_index);
    const char* arguments[] = {"-of", "VRT", "-b", band.c_str(), nullptr};
    GDALTranslateOptions* options = GDALTranslateOptionsNew(const_cast<char**>(arguments), nullptr);
    if (!options) fail(file, "cannot select its band: " + QuietGdalErrors::last_message());
    int usage_error = 0;
    GDALDatasetH copy = GDALTranslate("", GDALDataset::ToHandle(&source), options, &usage_error);
    GDALTranslateOptionsFree(options);
    if (!copy || usage_error)
        fail(file, "cannot select its band: " + QuietGdalErrors::last_message());
    return Dataset(GDALDataset::FromHandle(copy));
}

// Nodata (NaN) pixels get `fill`; in the reference grid negative heights become 0.
std::size_t finish_heights(std::vector<float>& values, float fill, const DemOptions& options,
                           std::size_t& negative) {
    std::size_t filled = 0;
    for (float& v : values) {
        if (std::isnan(v)) {
            v = fill;
            ++filled;
        }
        if (options.grid == DemGrid::reference && v < 0.0f) {
            // The public code's CreateModel: H(H < 0) = 0.
            v = 0.0f;
            ++negative;
        }
    }
    return filled;
}

// A CRS must be there, and be geographic or projected in metres; true when geographic.
bool check_crs(const OGRSpatialReference* srs, const fs::path& file) {
    if (!srs || srs->IsEmpty())
        fail(file,
             "has no coordinate reference system (CRS), so its pixel size and place are unknown; "
             "assign one (e.g. gdal_edit.py -a_srs EPSG:XXXX)");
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
    return geographic;
}

// The heights on a north-up metric grid, warped by GDAL from a geographic or rotated raster.
struct WarpedGrid {
    std::vector<float> values;
    std::size_t columns = 0, rows = 0;
    GeoTransform geotransform{};
    std::string crs_wkt;
};

WarpedGrid warp_to_metric_grid(GDALDataset& dataset, int band_index, const OGRSpatialReference& srs,
                               const GeoTransform& source_gt, const std::string& source_crs_wkt,
                               const fs::path& file) {
    WarpedGrid out;
    out.crs_wkt = source_crs_wkt;
    if (srs.IsGeographic()) {
        const double cx = double(dataset.GetRasterXSize()) / 2.0;
        const double cy = double(dataset.GetRasterYSize()) / 2.0;
        // Geographic rasters hold longitude along X and latitude along Y.
        const auto& gt = source_gt;
        const GeographicPoint centre{gt[3] + cx * gt[4] + cy * gt[5],
                                     gt[0] + cx * gt[1] + cy * gt[2]};
        OGRSpatialReference geographic_crs;
        geographic_crs.CopyGeogCSFrom(&srs);
        out.crs_wkt = local_transverse_mercator_wkt(centre, to_wkt(geographic_crs));
    }
    Dataset band_copy;
    GDALDataset* input = &dataset;
    if (dataset.GetRasterCount() != 1) {
        band_copy = single_band(dataset, band_index, file);
        input = band_copy.get();
    }
    const Dataset warped = warp(*input, out.crs_wkt, file);
    warped->GetGeoTransform(out.geotransform.data());
    if (!north_up(out.geotransform)) fail(file, "the warped grid is not north-up (GDAL)");
    out.columns = std::size_t(warped->GetRasterXSize());
    out.rows = std::size_t(warped->GetRasterYSize());
    if (double(out.columns) * double(out.rows) > max_dem_pixels)
        fail(file, fmt::format("warped to a metric grid it has {} x {} pixels, more than "
                               "{:.4g}; crop or coarsen it first",
                               out.columns, out.rows, max_dem_pixels));
    out.values.resize(out.columns * out.rows);
    if (warped->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, int(out.columns), int(out.rows),
                                           out.values.data(), int(out.columns), int(out.rows),
                                           GDT_Float32, 0, 0, nullptr) != CE_None)
        fail(file, "cannot read its warped pixels: " + QuietGdalErrors::last_message());
    return out;
}

// A metric pixel is between a millimetre and 100 km, and at most 1000 times longer one way than
// the other: anything else is a broken geotransform, whose map the path costs would sample at
// absurd counts (found by fuzzing: fuzz/regressions/dem_loader/).
void check_pixel_spacing(double spacing_x, double spacing_y, const fs::path& file) {
    if (!(spacing_x >= 1e-3 && spacing_x <= 1e5 && spacing_y >= 1e-3 && spacing_y <= 1e5 &&
          spacing_x <= 1e3 * spacing_y && spacing_y <= 1e3 * spacing_x))
        fail(file, fmt::format("its pixels are {:.6g} x {:.6g} m: a DEM's pixel is between 1 mm "
                               "and 100 km and at most 1000 times longer one way than the "
                               "other; its geotransform is broken",
                               spacing_x, spacing_y));
}

std::shared_ptr<const Terrain> read_dem(const fs::path& file, const DemOptions& options) {
    ensure_gdal_registered();
    QuietGdalErrors quiet;
    Dataset dataset(GDALDataset::Open(file.string().c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    if (!dataset) fail(file, "cannot be read as a raster: " + QuietGdalErrors::last_message());
    const int band_index = choose_band(*dataset, options, file);
    const OGRSpatialReference* srs = dataset->GetSpatialRef();
    const bool geographic = check_crs(srs, file);
    GeoTransform gt{};
    if (dataset->GetGeoTransform(gt.data()) != CE_None)
        fail(file, "has no geotransform (pixel size and position)");
    check_geotransform(gt, options, file);
    const std::size_t source_columns = std::size_t(dataset->GetRasterXSize());
    SourceHeights source = read_source(*dataset, band_index, file);
    if (source.nodata > 0 && !options.nodata_height) refuse_holes(source, source_columns, file);

    Georeference geo;
    geo.source_file = fs::absolute(file).lexically_normal().string();
    geo.source_crs_wkt = to_wkt(*srs);
    geo.source_geotransform = gt;
    geo.source_geographic = geographic;

    TerrainOrigin origin;
    origin.kind = TerrainKind::dem;
    origin.file = geo.source_file;
    origin.nodata_replaced = source.nodata;

    std::vector<float> values;
    std::size_t columns = source_columns;
    std::size_t rows = std::size_t(dataset->GetRasterYSize());
    bool metric = !geographic && north_up(gt);
    if (options.grid == DemGrid::metric && !metric) {
        WarpedGrid grid =
            warp_to_metric_grid(*dataset, band_index, *srs, gt, geo.source_crs_wkt, file);
        values = std::move(grid.values);
        columns = grid.columns;
        rows = grid.rows;
        gt = grid.geotransform;
        metric = true;
        geo.warped = true;
        geo.crs_wkt = grid.crs_wkt;
    } else {
        values = std::move(source.values);
        if (metric) geo.crs_wkt = geo.source_crs_wkt;
    }
    // Holes are filled only with the height the scenario asked for. Pixels a warp adds outside
    // the source's footprint (its corners) read as that height, or else as the DEM's lowest.
    const float fill = float(options.nodata_height.value_or(double(source.lowest)));
    origin.filled = finish_heights(values, fill, options, origin.negative_replaced);
    const double spacing_x = metric ? gt[1] : std::hypot(gt[1], gt[4]);
    const double spacing_y = metric ? -gt[5] : std::hypot(gt[2], gt[5]);
    if (metric) {
        check_pixel_spacing(spacing_x, spacing_y, file);
        geo.geotransform = gt;
        geo.origin_easting = gt[0] + 0.5 * gt[1];
        geo.origin_northing = gt[3] + (double(rows) - 0.5) * gt[5];
    }
    origin.description =
        fmt::format("DEM {} ({} x {} pixels of {:.6g}{}{})", file.filename().string(), columns,
                    rows, spacing_x, metric ? " m" : " degrees", geo.warped ? ", warped" : "");
    if (columns < 2 || rows < 2)
        fail(file, fmt::format("has {} x {} pixels; a DEM needs at least 2 x 2", columns, rows));
    return std::make_shared<const Terrain>(columns, rows, std::move(values), spacing_x, spacing_y,
                                           metric, std::move(geo), std::move(origin));
}

}  // namespace

std::shared_ptr<const Terrain> read_dem_raster(const std::string& gdal_name,
                                               const DemOptions& options) {
    return read_dem(gdal_name, options);
}

std::shared_ptr<const Terrain> load_dem(const std::filesystem::path& file,
                                        const DemOptions& options) {
    std::error_code ec;
    if (!fs::exists(file, ec)) fail(file, "file not found");
    if (fs::is_directory(file, ec)) fail(file, "is a directory, not a raster file");
    const auto canonical = fs::canonical(file, ec);
    const auto stamp = fs::last_write_time(file, ec).time_since_epoch().count();
    const std::string key = fmt::format(
        "dem|{}|{}|{}|{}|{}", (ec ? file : canonical).string(), stamp,
        options.grid == DemGrid::metric ? "metric" : "reference",
        options.nodata_height ? fmt::format("{}", *options.nodata_height) : "refuse", options.band);
    return detail::cached_terrain(key, [&] { return read_dem(file, options); });
}

}  // namespace starling::path_planning
