// The evolution strategies of the pagmo catalogue: CMA-ES and xNES. pagmo's own tolerance
// exits are off; the bridge applies ftol/xtol to each generation and restarts or stops
// (AlgorithmRecipe::bridge_convergence_test).

#include "recipe_helpers.hpp"
#include "recipes.hpp"

#include "starling/core/error.hpp"

#include <fmt/format.h>

#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/xnes.hpp>

#include <algorithm>
#include <cmath>

namespace starling::pagmo_bridge::detail::catalogue {

namespace {

// The convergence tests and restart rule the bridge applies to pagmo's evolution strategies
// (cmaes, xnes) in place of pagmo's own tolerances.
ParameterSpec ftol_parameter() {
    return real_parameter("ftol", 1e-6, 0.0, 1e300,
                          "converged when best and worst fitness of a generation differ by less");
}
ParameterSpec xtol_parameter() {
    return real_parameter("xtol", 1e-6, 0.0, 1e300,
                          "converged when every individual is closer than this to the best");
}
ParameterSpec restart_parameter() {
    return boolean_parameter(
        "restart", true,
        "on convergence start again from a new random population (false: end the run)");
}

// CMA-ES and xNES: 0 means the usual 4 + floor(3 ln D), at least pagmo's minimum of 5.
std::size_t evolution_strategy_population(const ParameterSet& p, std::size_t dimension) {
    const auto given = std::size_t(p.integer("population"));
    if (given != 0) return given;
    const auto automatic =
        std::size_t(4 + std::floor(3.0 * std::log(double(std::max<std::size_t>(dimension, 1)))));
    return std::max<std::size_t>(automatic, 5);
}

void check_evolution_strategy_population(const ParameterSet& p) {
    const auto size = p.integer("population");
    if (size != 0 && size < 5)
        throw ConfigError(parameter("population"),
                          fmt::format("pagmo needs at least 5 individuals (or 0 for 4 + 3 ln D), "
                                      "got {}",
                                      size));
}

}  // namespace

AlgorithmRecipe pagmo_cmaes() {
    return AlgorithmRecipe{
        .name = "pagmo-cmaes",
        .pagmo_name = "cmaes",
        .summary =
            "pagmo's CMA-ES ((mu/mu_w, lambda), rank-one and rank-mu updates); restarts "
            "when it converges",
        .reference = "Hansen 2016, The CMA evolution strategy: a tutorial; " + pagmo_reference(),
        .parameters =
            {
                population_parameter(0, 0,
                                     "lambda, offspring per generation; 0: 4 + floor(3 ln D)"),
                real_parameter("cc", -1.0, -1.0, 1.0,
                               "cumulation constant for C; -1: pagmo's default formula"),
                real_parameter("cs", -1.0, -1.0, 1.0,
                               "cumulation constant for sigma; -1: pagmo's default formula"),
                real_parameter("c1", -1.0, -1.0, 1.0,
                               "rank-one learning rate; -1: pagmo's default formula"),
                real_parameter("cmu", -1.0, -1.0, 1.0,
                               "rank-mu learning rate; -1: pagmo's default formula"),
                real_parameter("sigma0", 0.5, 1e-12, 1e6,
                               "initial step size, relative to each genotype range"),
                ftol_parameter(),
                xtol_parameter(),
                boolean_parameter("force_bounds", true,
                                  "clamp samples into the box inside pagmo; false: pagmo keeps "
                                  "out-of-box samples and the bridge evaluates their projection, "
                                  "where the flat fitness beyond the boundary can trap the mean "
                                  "outside the box (docs/pagmo.md)"),
                restart_parameter(),
            },
        .schedule = Schedule::per_generation,
        .bridge_convergence_test = true,
        .population = evolution_strategy_population,
        .validate = check_evolution_strategy_population,
        .make =
            [](const ParameterSet& p, unsigned generations, unsigned seed) {
                return pagmo::algorithm(pagmo::cmaes(
                    generations, p.real("cc"), p.real("cs"), p.real("c1"), p.real("cmu"),
                    p.real("sigma0"), 0.0, 0.0, true, p.boolean("force_bounds"), seed));
            },
    };
}

AlgorithmRecipe pagmo_xnes() {
    return AlgorithmRecipe{
        .name = "pagmo-xnes",
        .pagmo_name = "xnes",
        .summary = "pagmo's exponential natural evolution strategy; restarts when it converges",
        .reference = "Glasmachers et al. 2010; " + pagmo_reference(),
        .parameters =
            {
                population_parameter(0, 0,
                                     "lambda, offspring per generation; 0: 4 + floor(3 ln D)"),
                real_parameter("eta_mu", -1.0, -1.0, 1.0,
                               "mean learning rate; -1: pagmo's default (1)"),
                real_parameter("eta_sigma", -1.0, -1.0, 1.0,
                               "step-size learning rate; -1: pagmo's default formula"),
                real_parameter("eta_b", -1.0, -1.0, 1.0,
                               "covariance learning rate; -1: pagmo's default formula"),
                real_parameter("sigma0", -1.0, -1.0, 1.0,
                               "initial step size relative to each genotype range; -1: 0.5"),
                ftol_parameter(),
                xtol_parameter(),
                boolean_parameter("force_bounds", true,
                                  "clamp samples into the box inside pagmo; false: out-of-box "
                                  "samples are evaluated at their projection (docs/pagmo.md)"),
                restart_parameter(),
            },
        .schedule = Schedule::per_generation,
        .bridge_convergence_test = true,
        .population = evolution_strategy_population,
        .validate = check_evolution_strategy_population,
        .make =
            [](const ParameterSet& p, unsigned generations, unsigned seed) {
                return pagmo::algorithm(
                    pagmo::xnes(generations, p.real("eta_mu"), p.real("eta_sigma"), p.real("eta_b"),
                                p.real("sigma0"), 0.0, 0.0, true, p.boolean("force_bounds"), seed));
            },
    };
}

}  // namespace starling::pagmo_bridge::detail::catalogue
