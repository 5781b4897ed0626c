#pragma once
// The subcommands built into `starling`. Plugins add more through the registry.

#include "starling/core/registry.hpp"

#include <string>
#include <vector>

namespace starling::cli {

// Adds the components compiled into the executable (framework encodings, algorithms/,
// problems/) to the registry, each through its register_components function. Plugins, the
// built-in ones included, are loaded at run time (see main.cpp).
void register_builtin_components(Registry& registry);

int command_list(const std::vector<std::string>& args, const Registry& registry);
int command_run(const std::vector<std::string>& args, const Registry& registry);
int command_stats(const std::vector<std::string>& args, const Registry& registry);
// Under mpirun (built with MPI only): every rank calls it.
int command_run_mpi(const std::vector<std::string>& args, const Registry& registry);
int command_merge(const std::vector<std::string>& args, const Registry& registry);
int command_report(const std::vector<std::string>& args, const Registry& registry);

}  // namespace starling::cli
