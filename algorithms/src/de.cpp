#include "starling/algorithms/de.hpp"

#include "detail/population.hpp"

#include "starling/core/registry.hpp"

#include <limits>
#include <span>
#include <vector>

namespace starling::algorithms {

std::vector<ParameterSpec> De::parameters() {
    return {
        integer_parameter("population", 100, 4, 1e7,
                          "number of individuals (the paper: 100, run for 1000 iterations)"),
        real_parameter("F", 0.5, 0.0, 2.0, "differential weight (scale of the difference vector)"),
        real_parameter("CR", 0.9, 0.0, 1.0, "binomial crossover rate"),
    };
}

De::De(Settings settings) : settings_(settings) {}

De::Settings::Settings() : Settings(default_parameters({"de", "", De::parameters()})) {}

De::Settings::Settings(const ParameterSet& p)
    : population(std::size_t(p.integer("population"))),
      differential_weight(p.real("F")),
      crossover_rate(p.real("CR")) {}

void De::optimize(Run& run) const {
    detail::require_coordinates(run, "de");
    const auto D = Eigen::Index(run.dimension());
    const std::size_t N = settings_.population;
    const auto NN = Eigen::Index(N);
    const Bounds& box = run.bounds();
    Random& rng = run.random();
    const double F = settings_.differential_weight;
    const double CR = settings_.crossover_rate;

    Matrix X(D, NN);
    run.initialize(X);
    std::vector<Fitness> f(N, Run::worst());
    run.evaluate(X, f);
    run.end_initialization();

    Matrix trials(D, NN);
    std::vector<Fitness> trial_f(N);
    std::vector<double> crossover_draws(static_cast<std::size_t>(D));
    while (!run.should_stop()) {
        for (std::size_t i = 0; i < N; ++i) {
            // Three distinct indices, all different from i.
            std::size_t r1, r2, r3;
            do
                r1 = std::size_t(rng.below(N));
            while (r1 == i);
            do
                r2 = std::size_t(rng.below(N));
            while (r2 == i || r2 == r1);
            do
                r3 = std::size_t(rng.below(N));
            while (r3 == i || r3 == r1 || r3 == r2);
            const auto ii = Eigen::Index(i);
            const auto forced = Eigen::Index(rng.below(std::uint64_t(D)));
            // The crossover's draws, one per coordinate but the forced one, in one block: the
            // same numbers in the same order as drawing each where it is compared.
            const std::span<double> draws(crossover_draws.data(), std::size_t(D) - 1);
            rng.uniform(draws);
            for (Eigen::Index d = 0, next = 0; d < D; ++d) {
                double v = X(d, ii);
                if (d == forced || draws[std::size_t(next++)] < CR) {
                    v = X(d, Eigen::Index(r1)) +
                        F * (X(d, Eigen::Index(r2)) - X(d, Eigen::Index(r3)));
                    if (v < box.lower[d])
                        v = 0.5 * (box.lower[d] + X(d, ii));
                    else if (v > box.upper[d])
                        v = 0.5 * (box.upper[d] + X(d, ii));
                }
                trials(d, ii) = v;
            }
        }
        const std::size_t evaluated = run.evaluate(trials, trial_f);
        for (std::size_t i = 0; i < evaluated; ++i) {
            if (trial_f[i] <= f[i]) {
                f[i] = trial_f[i];
                X.col(Eigen::Index(i)) = trials.col(Eigen::Index(i));
            }
        }
        run.end_iteration();
    }
}

}  // namespace starling::algorithms
