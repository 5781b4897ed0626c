#pragma once
// The plugin's subcommands of `starling`, registered as CommandEntry.

#include "starling/core/registry.hpp"

#include <string>
#include <vector>

namespace starling::path_planning {

// starling plan SCENARIO.yaml [--algorithm spso] [--seed S] [--set KEY=VALUE]... [--out DIR]
int command_plan(const std::vector<std::string>& args, const Registry& registry);
// starling evaluate SCENARIO.yaml --encoding NAME --genotypes FILE.csv [--mode reference|safe]
int command_evaluate(const std::vector<std::string>& args, const Registry& registry);

// Builds the uav-path problem through the registry, as an experiment would.
AnyProblem make_registered_problem(const Registry& registry, const std::string& scenario,
                                   const std::string& mode, std::size_t nodes);

}  // namespace starling::path_planning
