#pragma once
// Registers the framework's own encodings: cartesian, phase-angle, spherical-chain,
// hyperspherical.

#include "starling/core/registry.hpp"

namespace starling::encodings {

void register_components(Registry& registry);

}  // namespace starling::encodings
