// Built-in terrain: synthetic hills from a seed, and flat ground. Neither needs a file.

#include "starling/core/error.hpp"
#include "starling/core/random.hpp"
#include "starling/core/vector_math.hpp"
#include "starling/path_planning/terrain/terrain.hpp"
#include "terrain_cache.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace starling::path_planning {

namespace {

struct GridSize {
    std::size_t columns;
    std::size_t rows;
};

GridSize grid_size(double width, double depth, double resolution, const char* what) {
    if (!(resolution > 0.0) || !(width > 0.0) || !(depth > 0.0))
        throw Error(fmt::format("{} terrain: size and resolution must be positive", what));
    const double columns = std::round(width / resolution) + 1.0;
    const double rows = std::round(depth / resolution) + 1.0;
    if (columns < 2 || rows < 2)
        throw Error(
            fmt::format("{} terrain: resolution {} m is larger than the map", what, resolution));
    if (columns * rows > 64e6)
        throw Error(
            fmt::format("{} terrain: {} x {} pixels is too many (at most 64 million); "
                        "use a coarser resolution",
                        what, columns, rows));
    return {std::size_t(columns), std::size_t(rows)};
}

// A grid placed on Earth at `origin` (map (0, 0)) through a local transverse Mercator.
Georeference builtin_georeference(std::size_t rows, double resolution,
                                  const std::optional<GeographicPoint>& origin) {
    Georeference geo;
    geo.geotransform = {-resolution / 2.0, resolution, 0.0, (double(rows) - 0.5) * resolution, 0.0,
                        -resolution};
    if (origin) {
        if (!(std::abs(origin->latitude) <= 85.0) || !(std::abs(origin->longitude) <= 180.0))
            throw Error(
                fmt::format("terrain origin ({}, {}): latitude must be within +-85 and "
                            "longitude within +-180 degrees",
                            origin->latitude, origin->longitude));
        geo.crs_wkt = local_transverse_mercator_wkt(*origin);
        geo.geographic_origin = origin;
    }
    return geo;
}

// One landform: an elliptical Gaussian bump (negative amplitude: a hollow or valley).
struct Landform {
    double x, y;           // centre, metres
    double along, across;  // standard deviations along and across its axis, metres
    double angle;          // axis direction, radians
    double amplitude;      // relative height
};

// The landscape is a sum of broad hills, long narrow ridges, valleys and a gentle tilt, with
// sizes scaled to the map: hills a tenth to a fifth of the map across, ridges up to half its
// length. Only Random's documented, platform-independent draws are used.
std::vector<Landform> draw_landforms(const SyntheticTerrainOptions& o, Random& random) {
    const double scale = std::min(o.width, o.depth);
    std::vector<Landform> forms;
    auto place = [&](double along_lo, double along_hi, double aspect_lo, double aspect_hi,
                     double amplitude_lo, double amplitude_hi) {
        Landform f;
        f.x = random.uniform(0.0, o.width);
        f.y = random.uniform(0.0, o.depth);
        f.along = scale * random.uniform(along_lo, along_hi);
        f.across = f.along * random.uniform(aspect_lo, aspect_hi);
        f.angle = random.uniform(0.0, std::numbers::pi);
        f.amplitude = random.uniform(amplitude_lo, amplitude_hi);
        forms.push_back(f);
    };
    const auto hills = 7 + random.below(5);
    for (std::uint64_t i = 0; i < hills; ++i)
        place(0.06, 0.16, 0.6, 1.0, 0.35, 1.0);
    const auto ridges = 2 + random.below(2);
    for (std::uint64_t i = 0; i < ridges; ++i)
        place(0.25, 0.45, 0.08, 0.16, 0.45, 0.9);
    const auto valleys = 2 + random.below(2);
    for (std::uint64_t i = 0; i < valleys; ++i)
        place(0.2, 0.4, 0.1, 0.2, -0.6, -0.3);
    return forms;
}

// Random heights on a square lattice, interpolated smoothly between lattice points.
class ValueNoise {
  public:
    ValueNoise(const SyntheticTerrainOptions& o, double spacing, double amplitude, Random& random)
        : spacing_(spacing),
          columns_(std::size_t(o.width / spacing) + 2),
          rows_(std::size_t(o.depth / spacing) + 2) {
        values_.resize(columns_ * rows_);
        for (double& v : values_)
            v = amplitude * random.uniform(-1.0, 1.0);
    }
    double operator()(double x, double y) const {
        const double fx = x / spacing_, fy = y / spacing_;
        const auto i = std::min(std::size_t(fx), columns_ - 2);
        const auto j = std::min(std::size_t(fy), rows_ - 2);
        const double tx = blend(fx - double(i)), ty = blend(fy - double(j));
        const double* row0 = values_.data() + j * columns_ + i;
        const double* row1 = row0 + columns_;
        const double bottom = row0[0] + tx * (row0[1] - row0[0]);
        const double top = row1[0] + tx * (row1[1] - row1[0]);
        return bottom + ty * (top - bottom);
    }

  private:
    static double blend(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }
    double spacing_;
    std::size_t columns_, rows_;
    std::vector<double> values_;
};

std::shared_ptr<const Terrain> make_synthetic(const SyntheticTerrainOptions& o) {
    const auto [columns, rows] = grid_size(o.width, o.depth, o.resolution, "synthetic");
    if (!(o.relief >= 0.0)) throw Error("synthetic terrain: relief must be >= 0");
    Random random(splitmix64(o.seed ^ 0x5EED7E22A1ull));
    const std::vector<Landform> forms = draw_landforms(o, random);
    // A gentle regional tilt, and texture from three octaves of smooth value noise (random
    // heights on square lattices of 600, 300 and 150 m, blended with a C2 quintic), so slopes
    // vary the way real ones do instead of repeating.
    const double tilt_angle = random.uniform(0.0, 2.0 * std::numbers::pi);
    const double tilt = random.uniform(0.05, 0.2);
    const std::vector<ValueNoise> texture{ValueNoise(o, 600.0, 0.12, random),
                                          ValueNoise(o, 300.0, 0.06, random),
                                          ValueNoise(o, 150.0, 0.03, random)};

    std::vector<double> raw(columns * rows);
    const double diagonal = std::hypot(o.width, o.depth);
    for (std::size_t r = 0; r < rows; ++r) {
        const double y = double(rows - 1 - r) * o.resolution;
        for (std::size_t c = 0; c < columns; ++c) {
            const double x = double(c) * o.resolution;
            double v = tilt *
                       ((x - o.width / 2) * vector_math::cos(tilt_angle) +
                        (y - o.depth / 2) * vector_math::sin(tilt_angle)) /
                       diagonal;
            for (const Landform& f : forms) {
                const double dx = x - f.x, dy = y - f.y;
                const double u =
                    (dx * vector_math::cos(f.angle) + dy * vector_math::sin(f.angle)) / f.along;
                const double w =
                    (-dx * vector_math::sin(f.angle) + dy * vector_math::cos(f.angle)) / f.across;
                const double q = 0.5 * (u * u + w * w);
                if (q < 40.0) v += f.amplitude * vector_math::exp(-q);
            }
            for (const ValueNoise& noise : texture)
                v += noise(x, y);
            raw[r * columns + c] = v;
        }
    }
    const auto [lo, hi] = std::minmax_element(raw.begin(), raw.end());
    const double low = *lo, span = *hi - *lo;
    std::vector<float> heights(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i)
        heights[i] = float(o.base + (span > 0 ? o.relief * (raw[i] - low) / span : 0.0));

    TerrainOrigin origin;
    origin.kind = TerrainKind::synthetic;
    origin.description =
        fmt::format("synthetic terrain, seed {} ({} x {} m at {} m, {}-{} m high)", o.seed, o.width,
                    o.depth, o.resolution, o.base, o.base + o.relief);
    return std::make_shared<const Terrain>(
        columns, rows, std::move(heights), o.resolution, o.resolution, true,
        builtin_georeference(rows, o.resolution, o.origin), std::move(origin));
}

std::string origin_key(const std::optional<GeographicPoint>& origin) {
    return origin ? fmt::format("{:.17g},{:.17g}", origin->latitude, origin->longitude) : "none";
}

}  // namespace

std::shared_ptr<const Terrain> synthetic_terrain(const SyntheticTerrainOptions& o) {
    const std::string key =
        fmt::format("synthetic|{}|{:.17g}|{:.17g}|{:.17g}|{:.17g}|{:.17g}|{}", o.seed, o.width,
                    o.depth, o.resolution, o.base, o.relief, origin_key(o.origin));
    return detail::cached_terrain(key, [&] { return make_synthetic(o); });
}

std::shared_ptr<const Terrain> flat_terrain(const FlatTerrainOptions& o) {
    const auto [columns, rows] = grid_size(o.width, o.depth, o.resolution, "flat");
    if (!std::isfinite(o.height)) throw Error("flat terrain: height must be a finite number");
    TerrainOrigin origin;
    origin.kind = TerrainKind::flat;
    origin.description = fmt::format("flat terrain at {} m ({} x {} m at {} m)", o.height, o.width,
                                     o.depth, o.resolution);
    return std::make_shared<const Terrain>(
        columns, rows, std::vector<float>(columns * rows, float(o.height)), o.resolution,
        o.resolution, true, builtin_georeference(rows, o.resolution, o.origin), std::move(origin));
}

}  // namespace starling::path_planning
