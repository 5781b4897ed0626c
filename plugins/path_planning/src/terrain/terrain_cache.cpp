#include "terrain_cache.hpp"

#include <map>
#include <mutex>

namespace starling::path_planning::detail {

std::shared_ptr<const Terrain> cached_terrain(
    const std::string& key, const std::function<std::shared_ptr<const Terrain>()>& make) {
    static std::mutex mutex;
    static std::map<std::string, std::weak_ptr<const Terrain>> cache;
    // Held while making, so two threads asking for the same terrain read it once.
    std::lock_guard lock(mutex);
    if (auto it = cache.find(key); it != cache.end())
        if (auto alive = it->second.lock()) return alive;
    auto terrain = make();
    cache[key] = terrain;
    return terrain;
}

}  // namespace starling::path_planning::detail
