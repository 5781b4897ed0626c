#pragma once
// The pagmo bridge's registration: the pagmo-* algorithms and the cec2013-f* / cec2014-f*
// problems. The starling executable calls it at start-up (plugins/pagmo/CMakeLists.txt).

#include "starling/core/registry.hpp"

namespace starling::pagmo_bridge {

void register_components(Registry& registry);

}  // namespace starling::pagmo_bridge
