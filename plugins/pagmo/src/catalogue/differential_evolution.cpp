// The differential evolution family of the pagmo catalogue: DE, self-adaptive DE (jDE, iDE)
// and DE 1220 (pDE). All run one generation per starling iteration.

#include "recipe_helpers.hpp"
#include "recipes.hpp"

#include "starling/core/error.hpp"

#include <fmt/format.h>

#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/sade.hpp>

#include <cmath>

namespace starling::pagmo_bridge::detail::catalogue {

namespace {

void check_allowed_variants(const ParameterSet& p) {
    const auto& variants = p.real_list("allowed_variants");
    if (variants.empty())
        throw ConfigError(parameter("allowed_variants"), "expected at least one variant");
    for (double v : variants)
        if (!(v >= 1 && v <= 18 && v == std::floor(v)))
            throw ConfigError(parameter("allowed_variants"),
                              fmt::format("variants are whole numbers 1-18, got {}", v));
}

}  // namespace

AlgorithmRecipe pagmo_de() {
    return AlgorithmRecipe{
        .name = "pagmo-de",
        .pagmo_name = "de",
        .summary =
            "pagmo's differential evolution (Storn & Price's ten variants; default "
            "rand/1/exp)",
        .reference = "Storn & Price 1997; " + pagmo_reference(),
        .parameters =
            {
                population_parameter(50, 5, "number of individuals"),
                real_parameter("F", 0.8, 0.0, 2.0, "differential weight"),
                real_parameter("CR", 0.9, 0.0, 1.0, "crossover probability"),
                integer_parameter("variant", 2, 1, 10,
                                  "pagmo's variant: 1 best/1/exp, 2 rand/1/exp, 3 "
                                  "rand-to-best/1/exp, 4 best/2/exp, 5 rand/2/exp, 6 best/1/bin, "
                                  "7 rand/1/bin, 8 rand-to-best/1/bin, 9 best/2/bin, 10 "
                                  "rand/2/bin"),
            },
        .schedule = Schedule::per_generation,
        .population = fixed_population,
        .validate = no_checks,
        .make =
            [](const ParameterSet& p, unsigned generations, unsigned seed) {
                // ftol = xtol = 0: see Schedule::per_generation (tolerance exits are moot).
                return pagmo::algorithm(pagmo::de(generations, p.real("F"), p.real("CR"),
                                                  as_unsigned(p, "variant"), 0.0, 0.0, seed));
            },
    };
}

AlgorithmRecipe pagmo_sade() {
    return AlgorithmRecipe{
        .name = "pagmo-sade",
        .pagmo_name = "sade",
        .summary =
            "pagmo's self-adaptive differential evolution (jDE or iDE adaptation of F and CR)",
        .reference = "Brest et al. 2006 (jDE); Elsayed et al. 2011 (iDE); " + pagmo_reference(),
        .parameters =
            {
                population_parameter(50, 7, "number of individuals"),
                integer_parameter("variant", 2, 1, 18,
                                  "mutation variant, pagmo's numbering 1-18 (2: rand/1/exp, "
                                  "7: rand/1/bin)"),
                integer_parameter("variant_adptv", 1, 1, 2, "adaptation: 1 jDE, 2 iDE"),
            },
        .schedule = Schedule::per_generation,
        .population = fixed_population,
        .validate = no_checks,
        .make =
            [](const ParameterSet& p, unsigned generations, unsigned seed) {
                return pagmo::algorithm(pagmo::sade(generations, as_unsigned(p, "variant"),
                                                    as_unsigned(p, "variant_adptv"), 0.0, 0.0, true,
                                                    seed));
            },
    };
}

AlgorithmRecipe pagmo_de1220() {
    return AlgorithmRecipe{
        .name = "pagmo-de1220",
        .pagmo_name = "de1220",
        .summary = "pagmo's DE 1220 (pDE): self-adaptive F, CR and mutation variant from a pool",
        .reference = "Elsayed et al. 2011; " + pagmo_reference(),
        .parameters =
            {
                population_parameter(50, 7, "number of individuals"),
                real_list_parameter("allowed_variants",
                                    std::vector<double>{2, 3, 7, 10, 13, 14, 15, 16},
                                    "the pool of mutation variants (pagmo's numbering 1-18)"),
                integer_parameter("variant_adptv", 1, 1, 2, "adaptation: 1 jDE, 2 iDE"),
            },
        .schedule = Schedule::per_generation,
        .population = fixed_population,
        .validate = check_allowed_variants,
        .make =
            [](const ParameterSet& p, unsigned generations, unsigned seed) {
                std::vector<unsigned> variants;
                for (double v : p.real_list("allowed_variants"))
                    variants.push_back(unsigned(v));
                return pagmo::algorithm(pagmo::de1220(
                    generations, variants, as_unsigned(p, "variant_adptv"), 0.0, 0.0, true, seed));
            },
    };
}

}  // namespace starling::pagmo_bridge::detail::catalogue
