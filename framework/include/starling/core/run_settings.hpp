#pragma once
// The settings every algorithm has because the Run applies them, not the optimizer: the
// constraint rule (constraints.hpp) and where the initial population comes from. The registry
// adds them to every algorithm it holds, a plugin's too, so they are read, validated, listed
// and set (YAML, `starling plan --set`) like any other parameter:
//
//   constraints     deb | death | penalty
//   penalty_weight  the penalty rule's weight (>= 0)
//   initialization  uniform: uniform in the genotype box;
//                   problem: the problem's own initial distribution (for paths: waypoints
//                   near the straight start-goal line), encoded into genotypes; uniform when
//                   the problem has none or the encoding cannot encode.
//
// An algorithm's entry chooses its defaults (spso keeps the public code's death penalty and
// uniform start; the competitors default to deb and the problem's start).

#include "starling/core/constraints.hpp"
#include "starling/core/parameters.hpp"

#include <string>
#include <vector>

namespace starling {

enum class Initialization : std::uint8_t { uniform, problem };

struct RunDefaults {
    ConstraintRule constraints = ConstraintRule::deb;
    double penalty_weight = 1000.0;
    Initialization initialization = Initialization::problem;
};

struct RunSettings {
    ConstraintHandling constraints;
    Initialization initialization = Initialization::uniform;
};

// The names of the run parameters, for readers that treat them apart (experiment-level keys).
const std::vector<std::string>& run_parameter_names();
std::vector<ParameterSpec> run_parameters(const RunDefaults& defaults);
// Reads the run parameters out of an algorithm's parameter set; values missing from it (a set
// built in code) keep RunSettings' defaults.
RunSettings run_settings(const ParameterSet& parameters);

std::string_view to_string(Initialization initialization);
// "uniform" or "problem"; throws starling::Error for anything else.
Initialization parse_initialization(std::string_view name);

}  // namespace starling
