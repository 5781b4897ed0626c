#include "starling/path_planning/register.hpp"

#include "commands/commands.hpp"
#include "starling/path_planning/cost/path_cost_term.hpp"
#include "starling/path_planning/problem/path_operators.hpp"
#include "starling/path_planning/problem/uav_path_problem.hpp"

#include <fmt/format.h>

namespace starling::path_planning {

namespace {

std::optional<CostMode> mode_parameter(const ParameterSet& p) {
    const std::string& mode = p.text("mode");
    if (mode == "reference") return CostMode::reference;
    if (mode == "safe") return CostMode::safe;
    return std::nullopt;
}

}  // namespace

void register_components(Registry& registry) {
    registry.add(ProblemEntry{
        {"uav-path",
         "UAV path planning on terrain with threats (Phung & Ha 2021): a scenario YAML file",
         {text_parameter("scenario", std::nullopt,
                         "scenario file (YAML), relative to the experiment file's folder"),
          integer_parameter("nodes", 0, 0, 100000,
                            "path points including start and goal (the paper's n: 12 or 22); "
                            "0: the scenario's"),
          choice_parameter("mode", "scenario", {"scenario", "reference", "safe"},
                           "cost model: reference (the public code's), safe (metres, real "
                           "flight checks), scenario (the file's own)"),
          real_parameter("corridor", UavPathProblem::default_corridor, 0.0, 10.0,
                         "initialization: problem starts waypoints near the straight start-goal "
                         "line, offset by up to this fraction of its length in x and y")}},
        [](const ParameterSet& p, const ProblemContext& context) {
            std::filesystem::path file = p.text("scenario");
            if (file.is_relative()) file = context.base_directory / file;
            return AnyProblem(make_uav_path_problem(file, mode_parameter(p),
                                                    std::size_t(p.integer("nodes")),
                                                    p.real("corridor"), context.registry));
        },
        // The label is part of every run's seed, so it depends on the parameters alone: the
        // scenario's stem, plus -n<nodes> when a number of nodes is given.
        [](const ParameterSet& p) {
            std::string label = std::filesystem::path(p.text("scenario")).stem().string();
            if (p.integer("nodes") != 0) label += fmt::format("-n{}", p.integer("nodes"));
            return label;
        }});
    register_path_operators(registry);
    register_cost_terms(registry);
    registry.add(CommandEntry{"plan", "plan one UAV path on a scenario (path-planning plugin)",
                              command_plan});
    registry.add(CommandEntry{"evaluate",
                              "cost of given path genotypes on a scenario, as CSV (path-planning "
                              "plugin)",
                              command_evaluate});
}

}  // namespace starling::path_planning
