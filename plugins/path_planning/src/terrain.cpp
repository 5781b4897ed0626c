#include "starling/path_planning/terrain.hpp"

#include "starling/error.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace starling::path_planning {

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
      heights_(std::move(heights)),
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
    if (heights_.size() != columns_ * rows_)
        throw Error("terrain: height grid size does not match columns x rows");
    if (!(spacing_x_ > 0.0) || !(spacing_y_ > 0.0))
        throw Error(fmt::format("terrain {}: pixel size must be positive", origin_.description));
    const auto [lo, hi] = std::minmax_element(heights_.begin(), heights_.end());
    min_height_ = *lo;
    max_height_ = *hi;
}

}  // namespace starling::path_planning
