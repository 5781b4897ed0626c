#include "starling/algorithms/de.hpp"

#include "detail/population.hpp"

#include "starling/core/registry.hpp"
#include "starling/core/vector_versions.hpp"

#include <limits>
#include <span>
#include <vector>

namespace starling::algorithms {

namespace {

// The binomial crossover of DE/rand/1 over n coordinates that are not the forced one: each takes
// the mutant a + F (b - c) where its draw is below CR, else keeps x; a mutant beyond a bound
// goes halfway from x to it. Each coordinate gets the value the scalar branches would give, in
// two loops the compiler vectorises: the arithmetic first, for every coordinate, then only
// selections. (GCC vectorises no loop that computes in a branch: floating-point operations may
// trap, so it does not compute them where the source does not, unless AVX-512's masks let it.)
// halfway holds 2 n doubles of scratch.
[[gnu::always_inline]] inline void cross_body(
    double* __restrict trial, double* __restrict halfway, const double* __restrict x,
    const double* __restrict a, const double* __restrict b, const double* __restrict c,
    const double* __restrict draws, const double* __restrict lower, const double* __restrict upper,
    double F, double CR, std::ptrdiff_t n) {
    double* __restrict to_lower = halfway;
    double* __restrict to_upper = halfway + n;
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        trial[k] = a[k] + F * (b[k] - c[k]);
        to_lower[k] = 0.5 * (lower[k] + x[k]);
        to_upper[k] = 0.5 * (upper[k] + x[k]);
    }
    for (std::ptrdiff_t k = 0; k < n; ++k) {
        const double mutant = trial[k];
        // Below lower a mutant is not above upper (lower <= upper): the order of the two
        // selections does not matter.
        double inside = mutant > upper[k] ? to_upper[k] : mutant;
        inside = mutant < lower[k] ? to_lower[k] : inside;
        trial[k] = draws[k] < CR ? inside : x[k];
    }
}

// cross: the body for AVX-512, AVX2 and the baseline, the same bits (vector_versions.hpp).
STARLING_VECTOR_FUNCTION(cross, cross_body,
                         (double* __restrict trial, double* __restrict halfway,
                          const double* __restrict x, const double* __restrict a,
                          const double* __restrict b, const double* __restrict c,
                          const double* __restrict draws, const double* __restrict lower,
                          const double* __restrict upper, double F, double CR, std::ptrdiff_t n),
                         (trial, halfway, x, a, b, c, draws, lower, upper, F, CR, n))

}  // namespace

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
    std::vector<double> halfway_scratch(2 * static_cast<std::size_t>(D));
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
            const auto forced = std::ptrdiff_t(rng.below(std::uint64_t(D)));
            // The crossover's draws, one per coordinate but the forced one, in one block: the
            // same numbers in the same order as drawing each where it is compared.
            const std::span<double> draws(crossover_draws.data(), std::size_t(D) - 1);
            rng.uniform(draws);
            double* trial = trials.col(ii).data();
            const double* x = X.col(ii).data();
            const double* a = X.col(Eigen::Index(r1)).data();
            const double* b = X.col(Eigen::Index(r2)).data();
            const double* c = X.col(Eigen::Index(r3)).data();
            const double* lower = box.lower.data();
            const double* upper = box.upper.data();
            // Coordinates before the forced one use draws 0 .., those after it the rest. The
            // forced one always takes the mutant: its call has a draw of 0 against a CR of 1.
            const std::ptrdiff_t after = forced + 1;
            const double zero_draw = 0.0;
            double* halfway = halfway_scratch.data();
            cross(trial, halfway, x, a, b, c, draws.data(), lower, upper, F, CR, forced);
            cross(trial + forced, halfway, x + forced, a + forced, b + forced, c + forced,
                  &zero_draw, lower + forced, upper + forced, F, 1.0, 1);
            cross(trial + after, halfway, x + after, a + after, b + after, c + after,
                  draws.data() + forced, lower + after, upper + after, F, CR, D - after);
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
