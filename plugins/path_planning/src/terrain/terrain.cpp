#include "starling/path_planning/terrain/terrain.hpp"

#include "starling/core/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace starling::path_planning {

namespace {

constexpr std::size_t huge_page = std::size_t(2) << 20;

// A copy of `heights` in memory aligned to 2 MiB and, on Linux, advised for transparent huge
// pages (grids under 1 MiB keep ordinary pages).
float* copy_to_page_friendly_memory(const std::vector<float>& heights) {
    const std::size_t bytes = std::max<std::size_t>(heights.size(), 1) * sizeof(float);
    const bool large = bytes >= huge_page / 2;
    const std::size_t alignment = large ? huge_page : alignof(std::max_align_t);
    const std::size_t rounded = (bytes + alignment - 1) / alignment * alignment;
    void* memory = std::aligned_alloc(alignment, rounded);
    if (!memory) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (large) madvise(memory, rounded, MADV_HUGEPAGE);  // advice only: failure is harmless
#endif
    std::memcpy(memory, heights.data(), heights.size() * sizeof(float));
    return static_cast<float*>(memory);
}

}  // namespace

void Terrain::Free::operator()(float* p) const {
    std::free(p);
}

void Terrain::build_block_maxima(const std::vector<float>& heights) {
    // Block (bc, br) of b x b cells holds the highest pixel of columns [b bc, b bc + b] and rows
    // [b br, b br + b] (clipped to the grid): the corners of its cells. A maximum is separable:
    // per row over each block's columns, then per block over its rows.
    std::vector<float> row_maxima;
    for (std::size_t level = 0; level < block_levels; ++level) {
        BlockLevel& b = blocks_[level];
        b.pixels = block_pixels(level);
        b.shift = block_shift(level);
        b.columns = (columns_ - 2) / b.pixels + 1;  // blocks of the cells' lower-left pixels
        b.rows = (rows_ - 2) / b.pixels + 1;
        row_maxima.assign(rows_ * b.columns, -std::numeric_limits<float>::infinity());
        for (std::size_t r = 0; r < rows_; ++r) {
            const float* line = heights.data() + r * columns_;
            for (std::size_t bc = 0; bc < b.columns; ++bc) {
                const std::size_t last = std::min(bc * b.pixels + b.pixels, columns_ - 1);
                float m = -std::numeric_limits<float>::infinity();
                for (std::size_t c = bc * b.pixels; c <= last; ++c)
                    m = std::max(m, line[c]);
                row_maxima[r * b.columns + bc] = m;
            }
        }
        b.maxima.assign(b.columns * b.rows, -std::numeric_limits<float>::infinity());
        for (std::size_t br = 0; br < b.rows; ++br) {
            const std::size_t last = std::min(br * b.pixels + b.pixels, rows_ - 1);
            float* out = b.maxima.data() + br * b.columns;
            for (std::size_t r = br * b.pixels; r <= last; ++r)
                for (std::size_t bc = 0; bc < b.columns; ++bc)
                    out[bc] = std::max(out[bc], row_maxima[r * b.columns + bc]);
        }
    }
}

std::string to_string(TerrainKind kind) {
    switch (kind) {
        case TerrainKind::dem:
            return "dem";
        case TerrainKind::synthetic:
            return "synthetic";
        case TerrainKind::flat:
            return "flat";
    }
    return "?";
}

Terrain::Terrain(std::size_t columns, std::size_t rows, std::vector<float> heights,
                 double spacing_x, double spacing_y, bool metric, Georeference georeference,
                 TerrainOrigin origin)
    : columns_(columns),
      rows_(rows),
      heights_(copy_to_page_friendly_memory(heights)),
      spacing_x_(spacing_x),
      spacing_y_(spacing_y),
      inverse_spacing_x_(1.0 / spacing_x),
      inverse_spacing_y_(1.0 / spacing_y),
      last_column_(double(columns) - 1.0),
      last_row_(double(rows) - 1.0),
      metric_(metric),
      georeference_(std::move(georeference)),
      origin_(std::move(origin)) {
    if (columns_ < 2 || rows_ < 2)
        throw Error(fmt::format("terrain {}: needs at least 2 x 2 pixels, has {} x {}",
                                origin_.description, columns_, rows_));
    if (heights.size() != columns_ * rows_)
        throw Error("terrain: height grid size does not match columns x rows");
    if (!(spacing_x_ > 0.0) || !(spacing_y_ > 0.0))
        throw Error(fmt::format("terrain {}: pixel size must be positive", origin_.description));
    for (std::size_t i = 0; i < heights.size(); ++i)
        if (!std::isfinite(heights[i]))
            throw Error(
                fmt::format("terrain {}: the height at column {}, row {} is not a finite "
                            "number",
                            origin_.description, i % columns_ + 1, i / columns_ + 1));
    const auto [lo, hi] = std::minmax_element(heights.begin(), heights.end());
    min_height_ = *lo;
    max_height_ = *hi;
    build_block_maxima(heights);
}

}  // namespace starling::path_planning
