#pragma once
// Registers every optimizer in algorithms/ and the names that pair one with an encoding.

#include "starling/core/registry.hpp"

namespace starling::algorithms {

void register_components(Registry& registry);

}  // namespace starling::algorithms
