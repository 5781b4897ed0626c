// The harmony search of the pagmo catalogue: improved harmony search, one new harmony per pagmo
// generation, its pitch and bandwidth schedules spanning one whole-run evolve().

#include "recipe_helpers.hpp"
#include "recipes.hpp"

#include "starling/core/error.hpp"

#include <pagmo/algorithms/ihs.hpp>

namespace starling::pagmo_bridge::detail::catalogue {

namespace {

void check_ihs(const ParameterSet& p) {
    if (p.real("ppar_min") > p.real("ppar_max"))
        throw ConfigError(parameter("ppar_min"), "ppar_min must not exceed ppar_max");
    if (p.real("bw_min") > p.real("bw_max"))
        throw ConfigError(parameter("bw_min"), "bw_min must not exceed bw_max");
}

}  // namespace

AlgorithmRecipe pagmo_ihs() {
    return AlgorithmRecipe{
        .name = "pagmo-ihs",
        .pagmo_name = "ihs",
        .summary =
            "pagmo's improved harmony search (one new harmony per generation; pitch and "
            "bandwidth schedules over the run)",
        .reference = "Mahdavi, Fesanghary & Damangir 2007; " + pagmo_reference(),
        .parameters =
            {
                population_parameter(50, 1,
                                     "harmony memory size (one starling iteration is this "
                                     "many generations)"),
                real_parameter("phmcr", 0.85, 0.0, 1.0, "probability of choosing from memory"),
                real_parameter("ppar_min", 0.35, 0.0, 1.0, "pitch adjustment rate at the start"),
                real_parameter("ppar_max", 0.99, 0.0, 1.0, "pitch adjustment rate at the end"),
                real_parameter("bw_min", 1e-5, 1e-300, 1.0, "bandwidth at the end (relative)"),
                real_parameter("bw_max", 1.0, 1e-300, 1.0, "bandwidth at the start (relative)"),
                generations_parameter(),
            },
        .schedule = Schedule::whole_run,
        .evaluations_per_generation = one,
        .generations_per_iteration = one_per_individual,  // one iteration: `population` generations
        .population = fixed_population,
        .validate = check_ihs,
        .make =
            [](const ParameterSet& p, unsigned generations, unsigned seed) {
                return pagmo::algorithm(pagmo::ihs(generations, p.real("phmcr"), p.real("ppar_min"),
                                                   p.real("ppar_max"), p.real("bw_min"),
                                                   p.real("bw_max"), seed));
            },
    };
}

}  // namespace starling::pagmo_bridge::detail::catalogue
