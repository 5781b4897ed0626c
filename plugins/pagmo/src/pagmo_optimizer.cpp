#include "starling/pagmo/pagmo_optimizer.hpp"

#include "algorithm_catalogue.hpp"
#include "run_problem.hpp"

#include "starling/core/error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

namespace starling::pagmo_bridge {

namespace {

using detail::AlgorithmRecipe;
using detail::RunLink;
using detail::Schedule;
using detail::StopEvolution;

// pagmo's engines take 32-bit seeds; they come from the run's random source, never from
// pagmo::random_device.
unsigned draw_seed(Random& random) {
    return unsigned(random.next_u64() >> 32);
}

// A uniformly random population, evaluated as one batch (one Run::evaluate call).
pagmo::population random_population(const pagmo::problem& problem, std::size_t size,
                                    Random& random) {
    return pagmo::population(problem, pagmo::bfe(pagmo::member_bfe{}), size, draw_seed(random));
}

// The bridge's stand-in for pagmo's cmaes/xnes ftol and xtol exits, applied to the population
// evolve() returns (the latest generation's samples). A population whose fitness spread is not
// finite (all +inf, or feasible and infeasible mixed) is not flat: an all-infeasible start is not
// convergence.
bool has_converged(const pagmo::population& population, double ftol, double xtol) {
    const auto& f = population.get_f();
    const auto& x = population.get_x();
    if (f.empty()) return false;
    std::size_t best = 0;
    double lowest = f[0][0], highest = f[0][0];
    for (std::size_t i = 1; i < f.size(); ++i) {
        if (f[i][0] < lowest) {
            lowest = f[i][0];
            best = i;
        }
        highest = std::max(highest, f[i][0]);
    }
    const double spread = highest - lowest;
    if (std::isfinite(spread) && spread < ftol) return true;
    double widest = 0.0;
    for (const auto& xi : x) {
        double squared = 0.0;
        for (std::size_t d = 0; d < xi.size(); ++d) {
            const double step = xi[d] - x[best][d];
            squared += step * step;
        }
        widest = std::max(widest, std::sqrt(squared));
    }
    return widest < xtol;
}

// Generations for one whole-run schedule: the user's, or as many as the run's budget allows.
unsigned plan_generations(const std::string& name, const ParameterSet& parameters, Run& run,
                          std::uint64_t evaluations_per_generation,
                          std::uint64_t generations_per_iteration) {
    if (const auto given = parameters.integer("generations"); given > 0) return unsigned(given);
    std::optional<std::uint64_t> generations;
    const Termination& termination = run.termination();
    if (termination.evaluations) {
        const std::uint64_t remaining = run.remaining_evaluations();
        generations = (remaining + evaluations_per_generation - 1) / evaluations_per_generation;
    }
    if (termination.iterations) {
        const std::uint64_t left = *termination.iterations > run.iteration()
                                       ? *termination.iterations - run.iteration()
                                       : 0;
        const std::uint64_t by_iterations = left * generations_per_iteration;
        generations = generations ? std::min(*generations, by_iterations) : by_iterations;
    }
    if (!generations)
        throw Error(
            fmt::format("{} runs one pagmo schedule over the whole run and plans its "
                        "generations from the run's evaluation or iteration budget; this "
                        "run has neither, so set the algorithm's 'generations' parameter",
                        name));
    return unsigned(
        std::clamp<std::uint64_t>(*generations, 1, std::numeric_limits<unsigned>::max()));
}

void evolve_per_generation(const AlgorithmRecipe& recipe, const ParameterSet& parameters, Run& run,
                           RunLink& link, const pagmo::problem& problem,
                           pagmo::population population) {
    Random& random = run.random();
    pagmo::algorithm algorithm = recipe.make(parameters, 1, draw_seed(random));
    const bool test_convergence = recipe.bridge_convergence_test;
    while (!run.should_stop()) {
        const std::uint64_t before = run.evaluations();
        population = algorithm.evolve(population);
        const bool idle = run.evaluations() == before;
        const bool converged =
            test_convergence &&
            (idle || has_converged(population, parameters.real("ftol"), parameters.real("xtol")));
        if (converged && parameters.boolean("restart")) {
            // A fresh population and a fresh algorithm object (its memory reset).
            population = random_population(problem, population.size(), random);
            algorithm = recipe.make(parameters, 1, draw_seed(random));
        } else if (converged || idle) {
            // An algorithm that stopped evaluating would otherwise loop without end.
            run.stop_by_optimizer();
        }
        link.end_iteration();
    }
}

void evolve_whole_run(const AlgorithmRecipe& recipe, const ParameterSet& parameters, Run& run,
                      RunLink& link, pagmo::population population) {
    Random& random = run.random();
    const std::uint64_t per_generation = recipe.evaluations_per_generation(population.size());
    const std::uint64_t per_iteration = recipe.generations_per_iteration(population.size());
    while (!run.should_stop()) {
        const unsigned generations =
            plan_generations(recipe.name, parameters, run, per_generation, per_iteration);
        pagmo::algorithm algorithm = recipe.make(parameters, generations, draw_seed(random));
        const std::uint64_t before = run.evaluations();
        link.end_iterations_every(per_generation * per_iteration);
        population = algorithm.evolve(population);
        link.end_iterations_every(0);
        // A schedule the user sized ('generations') may end between two iteration marks.
        link.close_partial_iteration();
        if (run.evaluations() == before) run.stop_by_optimizer();
    }
}

}  // namespace

PagmoOptimizer::PagmoOptimizer(const std::string& name, const ParameterSet& parameters)
    : recipe_(detail::find_recipe(name)), parameters_(parameters) {
    if (!recipe_)
        throw Error(fmt::format("'{}' is not a bridged pagmo algorithm; known: {}", name,
                                fmt::join(pagmo_algorithm_names(), ", ")));
    recipe_->validate(parameters_);
    try {
        // pagmo checks most values in its constructors: fail now, not at the first run.
        (void)recipe_->make(parameters_, 1, 0);
    } catch (const std::invalid_argument& e) {
        throw Error(fmt::format("{}: pagmo rejected the parameters: {}", name, e.what()));
    }
}

std::string PagmoOptimizer::name() const {
    return recipe_->name;
}

void PagmoOptimizer::optimize(Run& run) const {
    RunLink link(run);
    if (recipe_->finite_infeasible) link.replace_infinity_by(detail::infeasible_penalty);
    const pagmo::problem problem{detail::RunProblem(link)};
    const std::size_t size = recipe_->population(parameters_, run.dimension());
    bool initialized = false;
    try {
        pagmo::population population = random_population(problem, size, run.random());
        link.end_initialization();
        initialized = true;
        if (recipe_->schedule == Schedule::per_generation)
            evolve_per_generation(*recipe_, parameters_, run, link, problem, std::move(population));
        else
            evolve_whole_run(*recipe_, parameters_, run, link, std::move(population));
    } catch (const StopEvolution&) {
        // The budget ran out (or a stop condition held) inside pagmo's evolve().
        if (!initialized)
            link.end_initialization();
        else
            link.close_partial_iteration();
    } catch (const std::invalid_argument& e) {
        throw Error(fmt::format("{}: pagmo refused the run: {}", recipe_->name, e.what()));
    }
}

std::vector<AlgorithmEntry> pagmo_algorithm_entries() {
    std::vector<AlgorithmEntry> entries;
    for (const auto& recipe : detail::algorithm_catalogue()) {
        const std::string name = recipe.name;
        entries.push_back(AlgorithmEntry{{recipe.name, recipe.summary, recipe.parameters},
                                         "cartesian",
                                         recipe.reference,
                                         [name](const ParameterSet& p, const Registry&) {
                                             return AnyOptimizer(PagmoOptimizer(name, p));
                                         }});
    }
    return entries;
}

std::vector<std::string> pagmo_algorithm_names() {
    std::vector<std::string> names;
    for (const auto& recipe : detail::algorithm_catalogue())
        names.push_back(recipe.name);
    return names;
}

}  // namespace starling::pagmo_bridge
