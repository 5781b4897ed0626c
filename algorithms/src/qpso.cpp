#include "starling/algorithms/qpso.hpp"
#include "starling/core/vector_math.hpp"

#include "detail/population.hpp"
#include "detail/run_length.hpp"

#include "starling/core/registry.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace starling::algorithms {

std::vector<ParameterSpec> Qpso::parameters() {
    return {
        integer_parameter("population", 500, 1, 1e7, "number of particles (the paper: 500)"),
        real_parameter("beta_start", 1.0, 0.0, 10.0,
                       "contraction-expansion coefficient at the first iteration (Sun et al.)"),
        real_parameter("beta_end", 0.5, 0.0, 10.0,
                       "contraction-expansion coefficient at the end of the run (linear schedule)"),
    };
}

Qpso::Qpso(Settings settings) : settings_(settings) {}

Qpso::Settings::Settings() : Settings(default_parameters({"qpso", "", Qpso::parameters()})) {}

Qpso::Settings::Settings(const ParameterSet& p)
    : population(std::size_t(p.integer("population"))),
      beta_start(p.real("beta_start")),
      beta_end(p.real("beta_end")) {}

void Qpso::optimize(Run& run) const {
    const auto D = Eigen::Index(run.dimension());
    const auto M = Eigen::Index(settings_.population);
    const Bounds& box = run.bounds();
    Random& rng = run.random();

    Matrix X(D, M);
    run.initialize(X);
    std::vector<Fitness> f(std::size_t(M), Run::worst());
    run.evaluate(X, f);

    Matrix P = X;  // personal bests
    std::vector<Fitness> pf = f;
    Eigen::Index g = detail::best_index(pf);
    Vector global = P.col(g);
    Fitness global_f = pf[std::size_t(g)];
    Vector mbest(D);
    run.end_initialization();
    const detail::RunLength length(run, 10000 * std::uint64_t(D));

    // A particle's 3 D random numbers are drawn in one block, in the order the update uses them
    // (for each coordinate: the attractor's mix, the spread's draw, the sign); the D logarithms
    // are then taken in one call on the vector units. The same numbers as one at a time.
    const auto dimension = std::size_t(D);
    std::vector<double> draws(3 * dimension), spread_draws(dimension), logarithms(dimension);
    while (!run.should_stop()) {
        const double beta = settings_.beta_start +
                            (settings_.beta_end - settings_.beta_start) * length.fraction(run);
        mbest = P.rowwise().mean();
        for (Eigen::Index i = 0; i < M; ++i) {
            rng.uniform(draws);
            for (std::size_t d = 0; d < dimension; ++d)
                spread_draws[d] = 1.0 - draws[3 * d + 1];  // Random::uniform_open_zero()
            vector_math::log(spread_draws, logarithms);
            for (Eigen::Index d = 0; d < D; ++d) {
                const double a = draws[std::size_t(3 * d)];
                const double attractor = a * P(d, i) + (1.0 - a) * global[d];
                const double spread =
                    beta * std::abs(mbest[d] - X(d, i)) * -logarithms[std::size_t(d)];
                // attractor - spread is attractor + (-spread) to the bit (IEEE 754): choosing the
                // sign first leaves no branch on a coin flip, which the processor mispredicts
                // half the time.
                const double x =
                    attractor + (draws[std::size_t(3 * d + 2)] < 0.5 ? spread : -spread);
                X(d, i) = std::clamp(x, box.lower[d], box.upper[d]);
            }
        }
        const std::size_t evaluated = run.evaluate(X, f);
        for (std::size_t i = 0; i < evaluated; ++i) {
            if (f[i] < pf[i]) {
                pf[i] = f[i];
                P.col(Eigen::Index(i)) = X.col(Eigen::Index(i));
                if (f[i] < global_f) {
                    global_f = f[i];
                    global = X.col(Eigen::Index(i));
                }
            }
        }
        run.end_iteration();
    }
}

}  // namespace starling::algorithms
