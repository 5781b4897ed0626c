// The genetic algorithm of the pagmo catalogue: pagmo's simple GA, one generation per starling
// iteration.

#include "recipe_helpers.hpp"
#include "recipes.hpp"

#include "starling/core/error.hpp"

#include <fmt/format.h>

#include <pagmo/algorithms/sga.hpp>

namespace starling::pagmo_bridge::detail::catalogue {

namespace {

void check_sga(const ParameterSet& p) {
    const auto population = p.integer("population");
    if (p.integer("param_s") > population)
        throw ConfigError(parameter("param_s"),
                          fmt::format("param_s = {} exceeds the population ({})",
                                      p.integer("param_s"), population));
    if (p.text("crossover") == "sbx" && population % 2 != 0)
        throw ConfigError(
            parameter("population"),
            fmt::format("sbx crossover needs an even population, got {}", population));
}

}  // namespace

AlgorithmRecipe pagmo_sga() {
    return AlgorithmRecipe{
        .name = "pagmo-sga",
        .pagmo_name = "sga",
        .summary =
            "pagmo's simple genetic algorithm (selection, crossover, mutation; best of "
            "parents and children survive)",
        .reference = "Deb & Agrawal 1995 (SBX); Deb 2001; " + pagmo_reference(),
        .parameters =
            {
                population_parameter(50, 2, "number of individuals"),
                real_parameter("cr", 0.9, 0.0, 1.0, "crossover probability"),
                real_parameter("eta_c", 1.0, 1.0, 100.0, "SBX distribution index"),
                real_parameter("m", 0.02, 0.0, 1.0, "mutation probability per gene"),
                real_parameter("param_m", 1.0, 0.0, 100.0,
                               "polynomial mutation: distribution index in [1, 100]; gaussian or "
                               "uniform: width relative to the box, in [0, 1]"),
                integer_parameter("param_s", 2, 1, 1e7,
                                  "tournament size, or the truncation size for truncated "
                                  "selection"),
                choice_parameter("crossover", "exponential",
                                 {"exponential", "binomial", "sbx", "single"},
                                 "crossover operator"),
                choice_parameter("mutation", "polynomial", {"polynomial", "gaussian", "uniform"},
                                 "mutation operator"),
                choice_parameter("selection", "tournament", {"tournament", "truncated"},
                                 "selection operator"),
            },
        .schedule = Schedule::per_generation,
        .population = fixed_population,
        .validate = check_sga,
        .make =
            [](const ParameterSet& p, unsigned generations, unsigned seed) {
                return pagmo::algorithm(pagmo::sga(generations, p.real("cr"), p.real("eta_c"),
                                                   p.real("m"), p.real("param_m"),
                                                   as_unsigned(p, "param_s"), p.text("crossover"),
                                                   p.text("mutation"), p.text("selection"), seed));
            },
    };
}

}  // namespace starling::pagmo_bridge::detail::catalogue
