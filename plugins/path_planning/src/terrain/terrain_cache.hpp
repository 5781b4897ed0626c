#pragma once
// A process-wide cache of terrains: an experiment that builds eight scenarios on one DEM reads
// the file once. Entries are weak, so a terrain is freed when no problem uses it any more.

#include "starling/path_planning/terrain/terrain.hpp"

#include <functional>
#include <string>

namespace starling::path_planning::detail {

std::shared_ptr<const Terrain> cached_terrain(
    const std::string& key, const std::function<std::shared_ptr<const Terrain>()>& make);

}  // namespace starling::path_planning::detail
