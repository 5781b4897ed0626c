#include "starling/core/run_settings.hpp"

#include "starling/core/error.hpp"

#include <fmt/format.h>

namespace starling {

const std::vector<std::string>& run_parameter_names() {
    static const std::vector<std::string> names{"constraints", "penalty_weight", "initialization"};
    return names;
}

std::vector<ParameterSpec> run_parameters(const RunDefaults& defaults) {
    return {
        choice_parameter("constraints", std::string(to_string(defaults.constraints)),
                         {"deb", "death", "penalty"},
                         "how solutions compare when some are infeasible: Deb's feasibility "
                         "rules, the death penalty (+inf), or cost + penalty_weight x violation"),
        real_parameter("penalty_weight", defaults.penalty_weight, 0.0, {},
                       "weight of the violation under constraints: penalty"),
        choice_parameter("initialization", std::string(to_string(defaults.initialization)),
                         {"uniform", "problem"},
                         "initial population: uniform in the genotype box, or the problem's own "
                         "initial distribution (paths: near the straight start-goal line)"),
    };
}

RunSettings run_settings(const ParameterSet& p) {
    RunSettings s;
    if (p.has("constraints")) s.constraints.rule = parse_constraint_rule(p.text("constraints"));
    if (p.has("penalty_weight")) s.constraints.penalty_weight = p.real("penalty_weight");
    if (p.has("initialization")) s.initialization = parse_initialization(p.text("initialization"));
    return s;
}

std::string_view to_string(Initialization initialization) {
    return initialization == Initialization::problem ? "problem" : "uniform";
}

Initialization parse_initialization(std::string_view name) {
    if (name == "problem") return Initialization::problem;
    if (name == "uniform") return Initialization::uniform;
    throw Error(fmt::format("unknown initialization '{}': expected one of uniform, problem", name));
}

}  // namespace starling
