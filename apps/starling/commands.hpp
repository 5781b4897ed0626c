#pragma once
// The subcommands built into `starling`. Plugins add more through the registry.

#include "starling/registry.hpp"

#include <string>
#include <vector>

namespace starling::cli {

// Adds every built-in component (framework encodings, algorithms/, problems/ and the built-in
// plugins) to the registry, each through its register_components function.
void register_builtin_components(Registry& registry);
// Generated from the plugins' starling_builtin_plugin() declarations.
void register_builtin_plugins(Registry& registry);

int command_list(const std::vector<std::string>& args, const Registry& registry);
int command_run(const std::vector<std::string>& args, const Registry& registry);
int command_stats(const std::vector<std::string>& args, const Registry& registry);
int command_report(const std::vector<std::string>& args, const Registry& registry);

}  // namespace starling::cli
