#include "algorithm_catalogue.hpp"

#include "starling/error.hpp"

#include <fmt/format.h>

#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/gwo.hpp>
#include <pagmo/algorithms/ihs.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>

#include <algorithm>
#include <cmath>

namespace starling::pagmo_bridge::detail {

namespace {

const std::string pagmo_reference = "pagmo2 " PAGMO_VERSION " (Biscani & Izzo, JOSS 2020)";

ConfigLocation parameter(const std::string& name) {
    return {"", name};
}

unsigned as_unsigned(const ParameterSet& p, const std::string& name) {
    return unsigned(p.integer(name));
}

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

ParameterSpec population_parameter(std::int64_t default_size, std::int64_t minimum,
                                   const std::string& what) {
    return integer_parameter("population", default_size, double(minimum), 1e7, what);
}

// The generations of a whole-run schedule: 0 plans them from the run's budget.
ParameterSpec generations_parameter() {
    return integer_parameter("generations", 0, 0, 4e9,
                             "pagmo generations of one evolve() call; 0: as many as the run's "
                             "evaluation or iteration budget allows (the schedule then spans "
                             "the run)");
}

std::size_t fixed_population(const ParameterSet& p, std::size_t) {
    return std::size_t(p.integer("population"));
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

void no_checks(const ParameterSet&) {}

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

std::uint64_t one_per_individual(std::size_t population) {
    return population;
}
std::uint64_t one(std::size_t) {
    return 1;
}

std::vector<AlgorithmRecipe> build_catalogue() {
    std::vector<AlgorithmRecipe> recipes;

    recipes.push_back(AlgorithmRecipe{
        "pagmo-pso", "pso",
        "pagmo's particle swarm (constriction, lbest ring by default), one particle at a time",
        "Poli, Kennedy & Blackwell 2007; Clerc & Kennedy 2002; " + pagmo_reference,
        pso_parameters(), Schedule::whole_run, one_per_individual, one, false, false,
        fixed_population, no_checks,
        [](const ParameterSet& p, unsigned generations, unsigned seed) {
            return pagmo::algorithm(make_pso<pagmo::pso>(p, generations, seed));
        }});

    recipes.push_back(AlgorithmRecipe{
        "pagmo-pso-gen", "pso_gen",
        "pagmo's generational particle swarm: the whole swarm moves, then is evaluated as one "
        "batch",
        "Poli, Kennedy & Blackwell 2007; " + pagmo_reference, pso_parameters(), Schedule::whole_run,
        one_per_individual, one, false, false, fixed_population, no_checks,
        [](const ParameterSet& p, unsigned generations, unsigned seed) {
            auto algorithm = make_pso<pagmo::pso_gen>(p, generations, seed);
            // Each generation is one batch through the UDP's batch_fitness (one Run::evaluate).
            algorithm.set_bfe(pagmo::bfe(pagmo::member_bfe{}));
            return pagmo::algorithm(std::move(algorithm));
        }});

    recipes.push_back(AlgorithmRecipe{
        "pagmo-de",
        "de",
        "pagmo's differential evolution (Storn & Price's ten variants; default rand/1/exp)",
        "Storn & Price 1997; " + pagmo_reference,
        {
            population_parameter(50, 5, "number of individuals"),
            real_parameter("F", 0.8, 0.0, 2.0, "differential weight"),
            real_parameter("CR", 0.9, 0.0, 1.0, "crossover probability"),
            integer_parameter("variant", 2, 1, 10,
                              "pagmo's variant: 1 best/1/exp, 2 rand/1/exp, 3 rand-to-best/1/exp, "
                              "4 best/2/exp, 5 rand/2/exp, 6 best/1/bin, 7 rand/1/bin, "
                              "8 rand-to-best/1/bin, 9 best/2/bin, 10 rand/2/bin"),
        },
        Schedule::per_generation,
        {},
        {},
        false,
        false,
        fixed_population,
        no_checks,
        [](const ParameterSet& p, unsigned generations, unsigned seed) {
            // ftol = xtol = 0: see Schedule::per_generation (tolerance exits are moot).
            return pagmo::algorithm(pagmo::de(generations, p.real("F"), p.real("CR"),
                                              as_unsigned(p, "variant"), 0.0, 0.0, seed));
        }});

    recipes.push_back(AlgorithmRecipe{
        "pagmo-sade",
        "sade",
        "pagmo's self-adaptive differential evolution (jDE or iDE adaptation of F and CR)",
        "Brest et al. 2006 (jDE); Elsayed et al. 2011 (iDE); " + pagmo_reference,
        {
            population_parameter(50, 7, "number of individuals"),
            integer_parameter("variant", 2, 1, 18,
                              "mutation variant, pagmo's numbering 1-18 (2: rand/1/exp, "
                              "7: rand/1/bin)"),
            integer_parameter("variant_adptv", 1, 1, 2, "adaptation: 1 jDE, 2 iDE"),
        },
        Schedule::per_generation,
        {},
        {},
        false,
        false,
        fixed_population,
        no_checks,
        [](const ParameterSet& p, unsigned generations, unsigned seed) {
            return pagmo::algorithm(pagmo::sade(generations, as_unsigned(p, "variant"),
                                                as_unsigned(p, "variant_adptv"), 0.0, 0.0, true,
                                                seed));
        }});

    recipes.push_back(AlgorithmRecipe{
        "pagmo-de1220",
        "de1220",
        "pagmo's DE 1220 (pDE): self-adaptive F, CR and mutation variant from a pool",
        "Elsayed et al. 2011; " + pagmo_reference,
        {
            population_parameter(50, 7, "number of individuals"),
            real_list_parameter("allowed_variants",
                                std::vector<double>{2, 3, 7, 10, 13, 14, 15, 16},
                                "the pool of mutation variants (pagmo's numbering 1-18)"),
            integer_parameter("variant_adptv", 1, 1, 2, "adaptation: 1 jDE, 2 iDE"),
        },
        Schedule::per_generation,
        {},
        {},
        false,
        false,
        fixed_population,
        [](const ParameterSet& p) {
            const auto& variants = p.real_list("allowed_variants");
            if (variants.empty())
                throw ConfigError(parameter("allowed_variants"), "expected at least one variant");
            for (double v : variants)
                if (!(v >= 1 && v <= 18 && v == std::floor(v)))
                    throw ConfigError(parameter("allowed_variants"),
                                      fmt::format("variants are whole numbers 1-18, got {}", v));
        },
        [](const ParameterSet& p, unsigned generations, unsigned seed) {
            std::vector<unsigned> variants;
            for (double v : p.real_list("allowed_variants"))
                variants.push_back(unsigned(v));
            return pagmo::algorithm(pagmo::de1220(
                generations, variants, as_unsigned(p, "variant_adptv"), 0.0, 0.0, true, seed));
        }});

    recipes.push_back(AlgorithmRecipe{
        "pagmo-bee-colony",
        "bee_colony",
        "pagmo's artificial bee colony (employed, onlooker and scout bees with a trial limit)",
        "Karaboga & Basturk 2007; " + pagmo_reference,
        {
            population_parameter(20, 2,
                                 "number of food sources (the colony has twice as many bees)"),
            integer_parameter("limit", 20, 1, 1e9,
                              "trials without improvement before a food source is abandoned"),
            generations_parameter(),
        },
        Schedule::whole_run,
        // Employed bees (one per food source, the scout replacing one) then as many onlookers.
        [](std::size_t population) { return std::uint64_t(2 * population); },
        one,
        false,
        true,  // finite_infeasible
        fixed_population,
        no_checks,
        [](const ParameterSet& p, unsigned generations, unsigned seed) {
            return pagmo::algorithm(pagmo::bee_colony(generations, as_unsigned(p, "limit"), seed));
        }});

    recipes.push_back(AlgorithmRecipe{
        "pagmo-sga",
        "sga",
        "pagmo's simple genetic algorithm (selection, crossover, mutation; best of parents and "
        "children survive)",
        "Deb & Agrawal 1995 (SBX); Deb 2001; " + pagmo_reference,
        {
            population_parameter(50, 2, "number of individuals"),
            real_parameter("cr", 0.9, 0.0, 1.0, "crossover probability"),
            real_parameter("eta_c", 1.0, 1.0, 100.0, "SBX distribution index"),
            real_parameter("m", 0.02, 0.0, 1.0, "mutation probability per gene"),
            real_parameter("param_m", 1.0, 0.0, 100.0,
                           "polynomial mutation: distribution index in [1, 100]; gaussian or "
                           "uniform: width relative to the box, in [0, 1]"),
            integer_parameter("param_s", 2, 1, 1e7,
                              "tournament size, or the truncation size for truncated selection"),
            choice_parameter("crossover", "exponential",
                             {"exponential", "binomial", "sbx", "single"}, "crossover operator"),
            choice_parameter("mutation", "polynomial", {"polynomial", "gaussian", "uniform"},
                             "mutation operator"),
            choice_parameter("selection", "tournament", {"tournament", "truncated"},
                             "selection operator"),
        },
        Schedule::per_generation,
        {},
        {},
        false,
        false,
        fixed_population,
        [](const ParameterSet& p) {
            const auto population = p.integer("population");
            if (p.integer("param_s") > population)
                throw ConfigError(parameter("param_s"),
                                  fmt::format("param_s = {} exceeds the population ({})",
                                              p.integer("param_s"), population));
            if (p.text("crossover") == "sbx" && population % 2 != 0)
                throw ConfigError(
                    parameter("population"),
                    fmt::format("sbx crossover needs an even population, got {}", population));
        },
        [](const ParameterSet& p, unsigned generations, unsigned seed) {
            return pagmo::algorithm(pagmo::sga(generations, p.real("cr"), p.real("eta_c"),
                                               p.real("m"), p.real("param_m"),
                                               as_unsigned(p, "param_s"), p.text("crossover"),
                                               p.text("mutation"), p.text("selection"), seed));
        }});

    recipes.push_back(AlgorithmRecipe{
        "pagmo-cmaes",
        "cmaes",
        "pagmo's CMA-ES ((mu/mu_w, lambda), rank-one and rank-mu updates); restarts when it "
        "converges",
        "Hansen 2016, The CMA evolution strategy: a tutorial; " + pagmo_reference,
        {
            population_parameter(0, 0, "lambda, offspring per generation; 0: 4 + floor(3 ln D)"),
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
        Schedule::per_generation,
        {},
        {},
        true,
        false,
        evolution_strategy_population,
        check_evolution_strategy_population,
        [](const ParameterSet& p, unsigned generations, unsigned seed) {
            return pagmo::algorithm(pagmo::cmaes(generations, p.real("cc"), p.real("cs"),
                                                 p.real("c1"), p.real("cmu"), p.real("sigma0"), 0.0,
                                                 0.0, true, p.boolean("force_bounds"), seed));
        }});

    recipes.push_back(AlgorithmRecipe{
        "pagmo-xnes",
        "xnes",
        "pagmo's exponential natural evolution strategy; restarts when it converges",
        "Glasmachers et al. 2010; " + pagmo_reference,
        {
            population_parameter(0, 0, "lambda, offspring per generation; 0: 4 + floor(3 ln D)"),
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
        Schedule::per_generation,
        {},
        {},
        true,
        false,
        evolution_strategy_population,
        check_evolution_strategy_population,
        [](const ParameterSet& p, unsigned generations, unsigned seed) {
            return pagmo::algorithm(pagmo::xnes(generations, p.real("eta_mu"), p.real("eta_sigma"),
                                                p.real("eta_b"), p.real("sigma0"), 0.0, 0.0, true,
                                                p.boolean("force_bounds"), seed));
        }});

    recipes.push_back(AlgorithmRecipe{
        "pagmo-gwo",
        "gwo",
        "pagmo's grey wolf optimizer (alpha, beta, delta leaders; a decreases from 2 to 0 over "
        "the run)",
        "Mirjalili, Mirjalili & Lewis 2014; " + pagmo_reference,
        {
            population_parameter(50, 3, "number of wolves"),
            generations_parameter(),
        },
        Schedule::whole_run,
        one_per_individual,
        one,
        false,
        false,
        fixed_population,
        no_checks,
        [](const ParameterSet&, unsigned generations, unsigned seed) {
            return pagmo::algorithm(pagmo::gwo(generations, seed));
        }});

    recipes.push_back(AlgorithmRecipe{
        "pagmo-ihs",
        "ihs",
        "pagmo's improved harmony search (one new harmony per generation; pitch and bandwidth "
        "schedules over the run)",
        "Mahdavi, Fesanghary & Damangir 2007; " + pagmo_reference,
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
        Schedule::whole_run,
        one,
        one_per_individual,  // one starling iteration is `population` generations
        false,
        false,
        fixed_population,
        [](const ParameterSet& p) {
            if (p.real("ppar_min") > p.real("ppar_max"))
                throw ConfigError(parameter("ppar_min"), "ppar_min must not exceed ppar_max");
            if (p.real("bw_min") > p.real("bw_max"))
                throw ConfigError(parameter("bw_min"), "bw_min must not exceed bw_max");
        },
        [](const ParameterSet& p, unsigned generations, unsigned seed) {
            return pagmo::algorithm(pagmo::ihs(generations, p.real("phmcr"), p.real("ppar_min"),
                                               p.real("ppar_max"), p.real("bw_min"),
                                               p.real("bw_max"), seed));
        }});

    return recipes;
}

}  // namespace

const std::vector<AlgorithmRecipe>& algorithm_catalogue() {
    static const std::vector<AlgorithmRecipe> catalogue = build_catalogue();
    return catalogue;
}

const AlgorithmRecipe* find_recipe(const std::string& name) {
    for (const auto& recipe : algorithm_catalogue())
        if (recipe.name == name) return &recipe;
    return nullptr;
}

}  // namespace starling::pagmo_bridge::detail
