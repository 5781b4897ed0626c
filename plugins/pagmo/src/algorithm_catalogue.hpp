#pragma once
// What the bridge knows about each pagmo algorithm it offers: its starling name and parameters,
// how to build the pagmo object from them, and how its evolve() must be driven so that a run
// of many starling iterations is the same algorithm as one long pagmo run (docs/pagmo.md,
// "Generations").

#include "starling/pagmo/isa_guard.hpp"

#include "starling/core/parameters.hpp"

#include <pagmo/algorithm.hpp>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace starling::pagmo_bridge::detail {

enum class Schedule {
    // evolve(gen = 1) once per starling iteration, on one algorithm object built with
    // memory = true where pagmo has it: pagmo's state (adapted F/CR, CMA-ES/xNES distribution)
    // carries over, and tolerance exits can only end the generation already made.
    per_generation,
    // One evolve(gen = N) call for the whole run, N planned from the run's budget: the
    // algorithm's schedule or state lives inside one call (GWO's decreasing a, IHS's pitch and
    // bandwidth schedules, ABC's trial counters, PSO's positions in pagmo 2.18). Iterations are
    // ended from inside the evaluations, every evaluations_per_generation x
    // generations_per_iteration evaluations.
    whole_run,
};

struct AlgorithmRecipe {
    std::string name;        // starling name: "pagmo-de"
    std::string pagmo_name;  // pagmo's class: "de"
    std::string summary;
    std::string reference;
    std::vector<ParameterSpec> parameters;
    Schedule schedule = Schedule::per_generation;
    // whole_run only: fitness evaluations one pagmo generation makes, and how many generations
    // make one starling iteration (IHS makes one evaluation per generation).
    std::function<std::uint64_t(std::size_t population)> evaluations_per_generation;
    std::function<std::uint64_t(std::size_t population)> generations_per_iteration;
    // cmaes and xnes: pagmo's own ftol/xtol exits are switched off (they fire before the
    // generation's update, or before its evaluations, and would stall a stepped run) and the
    // bridge applies the same tests to each returned population, then restarts or stops.
    bool bridge_convergence_test = false;
    // pagmo 2.18's bee_colony turns fitness into onlooker weights 1 / (1 + f) and divides by their
    // sum: with every food source at +inf the sum is 0, the weights NaN, and its onlooker loop
    // never ends. For such algorithms pagmo is shown infeasible_penalty instead of +inf.
    bool finite_infeasible = false;
    // The population size for a genotype dimension (resolves "0 = automatic").
    std::function<std::size_t(const ParameterSet&, std::size_t dimension)> population;
    // Cross-parameter checks pagmo would only make inside evolve(); throws starling::ConfigError.
    std::function<void(const ParameterSet&)> validate;
    // The pagmo algorithm for `generations` generations with `seed`.
    std::function<pagmo::algorithm(const ParameterSet&, unsigned generations, unsigned seed)> make;
};

// Larger than any finite cost a starling problem reports, small enough that 1 / (1 + f) is still a
// normal double.
inline constexpr double infeasible_penalty = 1e300;

const std::vector<AlgorithmRecipe>& algorithm_catalogue();
// nullptr when no bridged algorithm has that name.
const AlgorithmRecipe* find_recipe(const std::string& name);

}  // namespace starling::pagmo_bridge::detail
