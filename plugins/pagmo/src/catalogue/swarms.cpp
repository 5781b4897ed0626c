// The swarm algorithms of the pagmo catalogue: particle swarm (one particle at a time, and
// generational), artificial bee colony, grey wolf optimizer. All are whole-run schedules.

#include "recipe_helpers.hpp"
#include "recipes.hpp"

#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/gwo.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>

namespace starling::pagmo_bridge::detail::catalogue {

namespace {

std::vector<ParameterSpec> pso_parameters() {
    return {
        population_parameter(50, 1, "number of particles"),
        real_parameter("omega", 0.7298, 0.0, 1.0,
                       "inertia weight (variants 1-4) or constriction factor (variants 5-6)"),
        real_parameter("eta1", 2.05, 0.0, 4.0, "cognitive (personal best) acceleration"),
        real_parameter("eta2", 2.05, 0.0, 4.0, "social (neighbourhood best) acceleration"),
        real_parameter("max_vel", 0.5, 0.0, 1.0,
                       "velocity limit as a fraction of each genotype range"),
        integer_parameter("variant", 5, 1, 6,
                          "pagmo's update rule: 1-4 canonical with inertia weight, 5 constriction "
                          "(Clerc & Kennedy), 6 fully informed (FIPS)"),
        integer_parameter("neighb_type", 2, 1, 4,
                          "swarm topology: 1 gbest, 2 lbest ring, 3 von Neumann, 4 adaptive "
                          "random"),
        integer_parameter("neighb_param", 4, 1, 1e7,
                          "topology parameter (lbest: neighbours; adaptive random: links)"),
        generations_parameter(),
    };
}

template <class Pso>
Pso make_pso(const ParameterSet& p, unsigned generations, unsigned seed) {
    // memory = true keeps the velocities if a second schedule follows the first.
    return Pso(generations, p.real("omega"), p.real("eta1"), p.real("eta2"), p.real("max_vel"),
               as_unsigned(p, "variant"), as_unsigned(p, "neighb_type"),
               as_unsigned(p, "neighb_param"), true, seed);
}

}  // namespace

AlgorithmRecipe pagmo_pso() {
    return AlgorithmRecipe{
        .name = "pagmo-pso",
        .pagmo_name = "pso",
        .summary =
            "pagmo's particle swarm (constriction, lbest ring by default), one particle at a time",
        .reference = "Poli, Kennedy & Blackwell 2007; Clerc & Kennedy 2002; " + pagmo_reference(),
        .parameters = pso_parameters(),
        .schedule = Schedule::whole_run,
        .evaluations_per_generation = one_per_individual,
        .generations_per_iteration = one,
        .population = fixed_population,
        .validate = no_checks,
        .make =
            [](const ParameterSet& p, unsigned generations, unsigned seed) {
                return pagmo::algorithm(make_pso<pagmo::pso>(p, generations, seed));
            },
    };
}

AlgorithmRecipe pagmo_pso_gen() {
    return AlgorithmRecipe{
        .name = "pagmo-pso-gen",
        .pagmo_name = "pso_gen",
        .summary =
            "pagmo's generational particle swarm: the whole swarm moves, then is evaluated "
            "as one batch",
        .reference = "Poli, Kennedy & Blackwell 2007; " + pagmo_reference(),
        .parameters = pso_parameters(),
        .schedule = Schedule::whole_run,
        .evaluations_per_generation = one_per_individual,
        .generations_per_iteration = one,
        .population = fixed_population,
        .validate = no_checks,
        .make =
            [](const ParameterSet& p, unsigned generations, unsigned seed) {
                auto algorithm = make_pso<pagmo::pso_gen>(p, generations, seed);
                // Each generation is one batch through the UDP's batch_fitness (one
                // Run::evaluate).
                algorithm.set_bfe(pagmo::bfe(pagmo::member_bfe{}));
                return pagmo::algorithm(std::move(algorithm));
            },
    };
}

AlgorithmRecipe pagmo_bee_colony() {
    return AlgorithmRecipe{
        .name = "pagmo-bee-colony",
        .pagmo_name = "bee_colony",
        .summary =
            "pagmo's artificial bee colony (employed, onlooker and scout bees with a trial limit)",
        .reference = "Karaboga & Basturk 2007; " + pagmo_reference(),
        .parameters =
            {
                population_parameter(20, 2,
                                     "number of food sources (the colony has twice as many bees)"),
                integer_parameter("limit", 20, 1, 1e9,
                                  "trials without improvement before a food source is abandoned"),
                generations_parameter(),
            },
        .schedule = Schedule::whole_run,
        // Employed bees (one per food source, the scout replacing one) then as many onlookers.
        .evaluations_per_generation =
            [](std::size_t population) { return std::uint64_t(2 * population); },
        .generations_per_iteration = one,
        .finite_infeasible = true,
        .population = fixed_population,
        .validate = no_checks,
        .make =
            [](const ParameterSet& p, unsigned generations, unsigned seed) {
                return pagmo::algorithm(
                    pagmo::bee_colony(generations, as_unsigned(p, "limit"), seed));
            },
    };
}

AlgorithmRecipe pagmo_gwo() {
    return AlgorithmRecipe{
        .name = "pagmo-gwo",
        .pagmo_name = "gwo",
        .summary =
            "pagmo's grey wolf optimizer (alpha, beta, delta leaders; a decreases from 2 "
            "to 0 over the run)",
        .reference = "Mirjalili, Mirjalili & Lewis 2014; " + pagmo_reference(),
        .parameters =
            {
                population_parameter(50, 3, "number of wolves"),
                generations_parameter(),
            },
        .schedule = Schedule::whole_run,
        .evaluations_per_generation = one_per_individual,
        .generations_per_iteration = one,
        .population = fixed_population,
        .validate = no_checks,
        .make =
            [](const ParameterSet&, unsigned generations, unsigned seed) {
                // pagmo's gwo has no setting besides its generations and seed.
                return pagmo::algorithm(pagmo::gwo(generations, seed));
            },
    };
}

}  // namespace starling::pagmo_bridge::detail::catalogue
