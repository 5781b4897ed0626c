#pragma once
// Registers the benchmark functions of problems/.

#include "starling/core/registry.hpp"

namespace starling::problems {

void register_components(Registry& registry);

}  // namespace starling::problems
