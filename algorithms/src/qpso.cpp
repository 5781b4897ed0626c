#include "starling/algorithms/qpso.hpp"
#include "starling/core/vector_math.hpp"

#include "detail/population.hpp"
#include "detail/run_length.hpp"

#include "starling/core/registry.hpp"

#include <cmath>
#include <limits>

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

    while (!run.should_stop()) {
        const double beta = settings_.beta_start +
                            (settings_.beta_end - settings_.beta_start) * length.fraction(run);
        mbest = P.rowwise().mean();
        for (Eigen::Index i = 0; i < M; ++i) {
            for (Eigen::Index d = 0; d < D; ++d) {
                const double a = rng.uniform();
                const double attractor = a * P(d, i) + (1.0 - a) * global[d];
                const double spread = beta * std::abs(mbest[d] - X(d, i)) *
                                      -vector_math::log(rng.uniform_open_zero());
                const double x = rng.uniform() < 0.5 ? attractor + spread : attractor - spread;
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
