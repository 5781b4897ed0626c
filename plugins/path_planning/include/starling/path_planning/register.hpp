#pragma once
// Registers the path-planning plugin: the `uav-path` problem, the GA path operators
// (path-add-node, path-delete-node, path-merge-nodes) and the `plan` and `evaluate` commands.

#include "starling/core/registry.hpp"

namespace starling::path_planning {

void register_components(Registry& registry);

}  // namespace starling::path_planning
