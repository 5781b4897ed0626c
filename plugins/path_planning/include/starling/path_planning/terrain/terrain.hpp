#pragma once
// Terrain: a grid of ground heights (metres above mean sea level) with its place on Earth.
//
// Storage is float32, row-major, row 0 the northern row, as GeoTIFF DEMs store it. Two views of
// the same grid serve the two cost modes:
//   - the map frame (safe mode): x east, y north, metres, (0, 0) at the centre of the south-west
//     pixel; height_at() interpolates bilinearly between pixel centres;
//   - pixel units (reference mode): x = 1-based column, y = 1-based row (row 1 north);
//     nearest_pixel() is the public code's H(round(y), round(x)).
// See georeference.hpp for the relation between the two frames and to the DEM's CRS.

#include "starling/path_planning/terrain/georeference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace starling::path_planning {

enum class TerrainKind { dem, synthetic, flat };
std::string to_string(TerrainKind kind);

// How a terrain was made, for metadata and messages.
struct TerrainOrigin {
    TerrainKind kind = TerrainKind::flat;
    std::filesystem::path file;  // DEM only
    std::string description;     // one line: "DEM x.tif (1045 x 879, 5 m)", "synthetic, seed 3"
    std::size_t nodata_replaced = 0;  // source pixels that were nodata (or NaN, infinite)
    std::size_t filled = 0;  // grid pixels given a fill height (holes, and a warp's corners)
    std::size_t negative_replaced = 0;  // pixels set from a negative value to 0 (reference grid)
};

class Terrain {
  public:
    // heights: columns * rows values, row 0 north. spacing_x/spacing_y: pixel size, in metres
    // when `metric` (else in the CRS's angular units: a geographic DEM as stored, which only
    // reference mode, working in pixels, may use).
    Terrain(std::size_t columns, std::size_t rows, std::vector<float> heights, double spacing_x,
            double spacing_y, bool metric, Georeference georeference, TerrainOrigin origin);

    std::size_t columns() const { return columns_; }
    std::size_t rows() const { return rows_; }
    double spacing_x() const { return spacing_x_; }
    double spacing_y() const { return spacing_y_; }
    bool metric() const { return metric_; }
    // Extent of the map frame: x in [0, width()], y in [0, depth()] (metres when metric()).
    double width() const { return double(columns_ - 1) * spacing_x_; }
    double depth() const { return double(rows_ - 1) * spacing_y_; }
    const float* data() const { return heights_.get(); }
    // 0-based column and row (row 0 north).
    float pixel(std::size_t column, std::size_t row) const {
        return heights_[row * columns_ + column];
    }
    float min_height() const { return min_height_; }
    float max_height() const { return max_height_; }

    // Maxima over blocks of pixels, for clearance checks that skip what is clearly high:
    // level 0 has blocks of 8 x 8 cells, level 1 of 64 x 64. A level-L block of b x b cells
    // holds the highest pixel of [b k, b k + b] in each direction, so a bilinear height anywhere
    // in it is at most that value.
    static constexpr std::size_t block_levels = 2;
    static constexpr unsigned block_shift(std::size_t level) { return level == 0 ? 3 : 6; }
    static constexpr std::size_t block_pixels(std::size_t level) {
        return std::size_t(1) << block_shift(level);
    }
    // The maximum of one block (0-based block column and row) at a level.
    float block(std::size_t level, std::size_t block_column, std::size_t block_row) const {
        const BlockLevel& b = blocks_[level];
        return b.maxima[block_row * b.columns + block_column];
    }
    std::size_t block_columns(std::size_t level) const { return blocks_[level].columns; }
    std::size_t block_rows(std::size_t level) const { return blocks_[level].rows; }
    // The highest block maximum over the bounding box of two map points, at a level.
    float block_maximum(std::size_t level, double x1, double y1, double x2, double y2) const {
        const BlockLevel& b = blocks_[level];
        const auto [c1, r1] = block_of(b, x1, y1);
        const auto [c2, r2] = block_of(b, x2, y2);
        float highest = -std::numeric_limits<float>::infinity();
        for (std::size_t r = std::min(r1, r2); r <= std::max(r1, r2); ++r)
            for (std::size_t c = std::min(c1, c2); c <= std::max(c1, c2); ++c)
                highest = std::max(highest, b.maxima[r * b.columns + c]);
        return highest;
    }

    const Georeference& georeference() const { return georeference_; }
    const TerrainOrigin& origin() const { return origin_; }

    // Bilinear height at map point (x, y); a point outside the map is clamped onto its edge.
    double height_at(double x, double y) const {
        double fx = x * inverse_spacing_x_;
        double fy = double(rows_ - 1) - y * inverse_spacing_y_;  // row coordinate, 0 = north
        fx = fx < 0.0 ? 0.0 : (fx > last_column_ ? last_column_ : fx);
        fy = fy < 0.0 ? 0.0 : (fy > last_row_ ? last_row_ : fy);
        std::size_t c = std::size_t(fx);
        std::size_t r = std::size_t(fy);
        if (c >= columns_ - 1) c = columns_ - 2;
        if (r >= rows_ - 1) r = rows_ - 2;
        const double tx = fx - double(c);
        const double ty = fy - double(r);
        const float* p = heights_.get() + r * columns_ + c;
        const double top = double(p[0]) + tx * (double(p[1]) - double(p[0]));
        const double bottom =
            double(p[columns_]) + tx * (double(p[columns_ + 1]) - double(p[columns_]));
        return top + ty * (bottom - top);
    }
    // Asks the memory system for the pixels height_at(x, y) will read (a hint: no effect on
    // any value). Evaluations read a DEM of megabytes at scattered places.
    void prefetch(double x, double y) const {
        double fx = x * inverse_spacing_x_;
        double fy = double(rows_ - 1) - y * inverse_spacing_y_;
        fx = fx < 0.0 ? 0.0 : (fx > last_column_ ? last_column_ : fx);
        fy = fy < 0.0 ? 0.0 : (fy > last_row_ ? last_row_ : fy);
        const std::size_t c = std::min(std::size_t(fx), columns_ - 2);
        const std::size_t r = std::min(std::size_t(fy), rows_ - 2);
        const float* p = heights_.get() + r * columns_ + c;
        __builtin_prefetch(p);
        __builtin_prefetch(p + columns_);
    }
    bool inside_map(double x, double y) const {
        return x >= 0.0 && x <= width() && y >= 0.0 && y <= depth();
    }

    // The public code's lookup H(round(y), round(x)) in 1-based pixel units, MATLAB rounding
    // (halves away from zero). Returns false when the rounded pixel is outside the grid.
    bool nearest_pixel(double x_px, double y_px, float& height) const {
        const double c = std::round(x_px);
        const double r = std::round(y_px);
        if (!(c >= 1.0 && c <= double(columns_) && r >= 1.0 && r <= double(rows_))) return false;
        height = heights_[(std::size_t(r) - 1) * columns_ + std::size_t(c) - 1];
        return true;
    }

  private:
    std::size_t columns_;
    std::size_t rows_;
    struct Free {
        void operator()(float* p) const;
    };
    // Heights in memory the kernel may back with huge pages: every evaluation reads a DEM of a
    // few megabytes at scattered places, and with 4 KiB pages most of those reads miss the TLB.
    std::unique_ptr<float[], Free> heights_;
    double spacing_x_;
    double spacing_y_;
    double inverse_spacing_x_;
    double inverse_spacing_y_;
    double last_column_;
    double last_row_;
    bool metric_;
    struct BlockLevel {
        std::size_t pixels = 8;
        unsigned shift = 3;  // pixels = 2^shift: the clearance check finds blocks by shifting
        std::size_t columns = 0;
        std::size_t rows = 0;
        std::vector<float> maxima;
    };
    std::pair<std::size_t, std::size_t> block_of(const BlockLevel& b, double x, double y) const {
        double fx = x * inverse_spacing_x_;
        double fy = double(rows_ - 1) - y * inverse_spacing_y_;
        fx = fx < 0.0 ? 0.0 : (fx > last_column_ ? last_column_ : fx);
        fy = fy < 0.0 ? 0.0 : (fy > last_row_ ? last_row_ : fy);
        // A shift, not a division by b.pixels: this runs twice per end of every run of samples
        // of every segment, and a 64-bit division was most of the safe mode's clearance check.
        return {std::min(std::size_t(fx) >> b.shift, b.columns - 1),
                std::min(std::size_t(fy) >> b.shift, b.rows - 1)};
    }
    void build_block_maxima(const std::vector<float>& heights);

    float min_height_ = 0.0f;
    float max_height_ = 0.0f;
    BlockLevel blocks_[block_levels];
    Georeference georeference_;
    TerrainOrigin origin_;
};

// --- Where terrain comes from ---

// Which grid of a DEM to build. metric: heights over the map frame in metres (a geographic or
// rotated DEM is warped in memory, bilinearly, to a north-up local projection); negative
// heights are kept (land below sea level exists). reference: the raster exactly as stored, as
// the public code reads it, with every negative value set to 0 as its CreateModel does.
enum class DemGrid { metric, reference };

struct DemOptions {
    DemGrid grid = DemGrid::metric;
    // Nodata pixels (the band's nodata value, NaN or infinite) in the source: refused when unset
    // (a silently invented ground is worse than an error); when set, they get this height (0
    // reads them as sea level, which is what they are along the coast of island DEMs). Pixels a
    // warp adds outside the source's footprint get it too, or else the DEM's lowest height.
    std::optional<double> nodata_height;
    // The band of heights, by its name (GDAL band description); empty: the raster must have
    // exactly one band.
    std::string band;
};

// Reads a GeoTIFF (or any raster GDAL reads) as terrain. Throws starling::Error naming the file
// when it is missing or unreadable; has several bands and none is named (or the named one is
// absent); has no CRS or geotransform, a projected CRS not in metres, a zero, non-finite or
// mirrored pixel size (or, in the reference grid, a rotated or sheared one); fewer than 2 x 2 or
// more than 100 million pixels; no valid pixel, nodata holes without nodata_height, a height
// beyond +-12 km, or one height everywhere. Results are cached per (file, modification time,
// options) for the life of the process.
std::shared_ptr<const Terrain> load_dem(const std::filesystem::path& file,
                                        const DemOptions& options = {});
// The same reading and checks for any name GDAL opens (a /vsimem/ buffer, say), without the
// cache: the fuzzing harness's way in (fuzz/harnesses/dem_loader.cpp).
std::shared_ptr<const Terrain> read_dem_raster(const std::string& gdal_name,
                                               const DemOptions& options = {});

// Hills, ridges and valleys of realistic scale, the same for the same options on every run.
struct SyntheticTerrainOptions {
    std::uint64_t seed = 1;
    double width = 5000.0;                  // metres, west-east
    double depth = 5000.0;                  // metres, south-north
    double resolution = 10.0;               // metres per pixel
    double base = 20.0;                     // lowest ground, metres above sea level
    double relief = 300.0;                  // highest minus lowest ground, metres
    std::optional<GeographicPoint> origin;  // where map (0, 0) is on Earth, if anywhere
};
std::shared_ptr<const Terrain> synthetic_terrain(const SyntheticTerrainOptions& options);

struct FlatTerrainOptions {
    double height = 0.0;
    double width = 2000.0;
    double depth = 2000.0;
    double resolution = 10.0;
    std::optional<GeographicPoint> origin;
};
std::shared_ptr<const Terrain> flat_terrain(const FlatTerrainOptions& options);

}  // namespace starling::path_planning
