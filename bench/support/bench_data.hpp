#pragma once
// Where the benchmark programs find their inputs: the scenarios of this source tree and the
// shared data next to it (../shared, which a benchmark that needs the DEM skips without).
// STARLING_SOURCE_DIR and STARLING_SHARED_DIR come from starling_add_benchmark().

#include <filesystem>
#include <string>

namespace starling::bench {

// configs/scenarios/<name>.yaml of this source tree.
inline std::filesystem::path source_scenario(const std::string& name) {
    return std::filesystem::path(STARLING_SOURCE_DIR) / "configs/scenarios" / (name + ".yaml");
}

// Is the shared DEM of the christmas scenarios (../shared/data/ChrismasTerrain.tif) there?
inline bool have_shared_dem() {
    return std::filesystem::exists(std::filesystem::path(STARLING_SHARED_DIR) /
                                   "data/ChrismasTerrain.tif");
}

}  // namespace starling::bench
