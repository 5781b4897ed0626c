#include "starling/algorithms/pso.hpp"

#include "detail/periodic.hpp"
#include "detail/population.hpp"

#include "starling/core/registry.hpp"
#include "starling/core/vector_versions.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace starling::algorithms {

namespace {

// The update of one coordinate that is not periodic: velocity, its limit, position, and
// "velocity mirroring" at a bound (the velocity turns, so it moves back next time).
inline void move_coordinate(double& x, double& v, double p, double best, double r1, double r2,
                            double lower, double upper, double limit, double w, double c1,
                            double c2) {
    const double velocity =
        std::clamp(w * v + c1 * r1 * (p - x) + c2 * r2 * (best - x), -limit, limit);
    const double moved = x + velocity;
    const bool outside = moved < lower || moved > upper;
    v = outside ? -velocity : velocity;
    x = outside ? std::clamp(moved, lower, upper) : moved;
}

// The velocity and position update of one particle over its d coordinates, none of them
// periodic: r holds its 2 d random numbers (r1, r2 of coordinate 0, then of coordinate 1, ...).
// A loop the compiler vectorises (the clamp and the mirroring become blends). The arrays never
// overlap (restrict): without that promise GCC needs more run-time overlap checks than it is
// willing to make, and leaves the loop scalar.
[[gnu::always_inline]] inline void move_particle_body(
    double* __restrict x, double* __restrict v, const double* __restrict p,
    const double* __restrict best, const double* __restrict r, const double* __restrict lower,
    const double* __restrict upper, const double* __restrict limit, double w, double c1, double c2,
    std::ptrdiff_t d) {
    for (std::ptrdiff_t k = 0; k < d; ++k)
        move_coordinate(x[k], v[k], p[k], best[k], r[2 * k], r[2 * k + 1], lower[k], upper[k],
                        limit[k], w, c1, c2);
}

// move_particle: the body for AVX-512, AVX2 and the baseline, the same bits
// (vector_versions.hpp). A tenth of an SPSO run on two lanes, half that on eight.
STARLING_VECTOR_FUNCTION(move_particle, move_particle_body,
                         (double* __restrict x, double* __restrict v, const double* __restrict p,
                          const double* __restrict best, const double* __restrict r,
                          const double* __restrict lower, const double* __restrict upper,
                          const double* __restrict limit, double w, double c1, double c2,
                          std::ptrdiff_t d),
                         (x, v, p, best, r, lower, upper, limit, w, c1, c2, d))

}  // namespace

std::vector<ParameterSpec> Pso::parameters() {
    return {
        integer_parameter("population", 500, 2, 1e7, "number of particles (the paper: 500)"),
        real_parameter("w", 1.0, 0.0, 10.0, "initial inertia weight"),
        real_parameter("w_damping", 0.98, 0.0, 1.0,
                       "inertia is multiplied by this every iteration"),
        real_parameter("c1", 1.5, 0.0, 10.0, "cognitive coefficient (pull to the personal best)"),
        real_parameter("c2", 1.5, 0.0, 10.0, "social coefficient (pull to the global best)"),
        real_parameter("velocity_fraction", 0.5, 0.0, 1.0,
                       "velocity limit as a fraction of each genotype range"),
        choice_parameter("update", "asynchronous", {"synchronous", "asynchronous"},
                         "when the global best moves: after the whole swarm (the paper's "
                         "algorithm 1) or after each particle (the public code)"),
    };
}

Pso::Settings::Settings() : Settings(default_parameters({"pso", "", Pso::parameters()})) {}

Pso::Settings::Settings(const ParameterSet& p)
    : population(std::size_t(p.integer("population"))),
      inertia(p.real("w")),
      inertia_damping(p.real("w_damping")),
      c1(p.real("c1")),
      c2(p.real("c2")),
      velocity_fraction(p.real("velocity_fraction")),
      asynchronous(p.text("update") == "asynchronous") {}

// One function of about 80 lines, on purpose: it is the paper's loop (algorithm 1, and the
// public code's asynchronous variant) read top to bottom; `step` is a lambda over the swarm's
// arrays, and the hot loop is move_particle. spso_plus.cpp's Swarm is the
// same loop with its mechanisms, split into phases.
void Pso::optimize(Run& run) const {
    const auto D = Eigen::Index(run.dimension());
    const auto M = Eigen::Index(settings_.population);
    const Bounds& box = run.bounds();
    Random& rng = run.random();
    const Vector vmax = settings_.velocity_fraction * (box.upper - box.lower);

    Matrix X(D, M), V = Matrix::Zero(D, M);
    run.initialize(X);
    std::vector<Fitness> f(std::size_t(M), Run::worst());
    run.evaluate(X, f);

    Matrix P = X;  // personal bests
    std::vector<Fitness> pf = f;
    Eigen::Index g = detail::best_index(std::span<const Fitness>(pf));
    Vector global = P.col(g);
    Fitness global_f = pf[std::size_t(g)];
    run.end_initialization();

    // Moves particle i one step; X and V are updated in place. The particle's 2 D random numbers
    // are drawn in one block, in the order the loop uses them (r1, r2 for coordinate 0, then
    // coordinate 1, ...): the same numbers as drawing them one at a time, only cheaper. The
    // coordinates an encoding declares periodic (an angle spanning one turn) are pulled the
    // short way round and wrapped instead of mirrored; without them, the usual case, the whole
    // particle goes through move_particle.
    std::vector<double> draws(std::size_t(2 * D));
    const double c1 = settings_.c1, c2 = settings_.c2;
    const double* lower = box.lower.data();
    const double* upper = box.upper.data();
    const double* limit = vmax.data();
    const std::vector<char> periodic =
        detail::periodic_flags(std::size_t(D), run.encoding().periodic_coordinates());
    const bool any_periodic = std::find(periodic.begin(), periodic.end(), 1) != periodic.end();
    auto step = [&](Eigen::Index i, double w) {
        rng.uniform(draws);
        const double* r = draws.data();
        double* x_i = X.col(i).data();
        double* v_i = V.col(i).data();
        const double* p_i = P.col(i).data();
        const double* best = global.data();
        if (!any_periodic) {
            move_particle(x_i, v_i, p_i, best, r, lower, upper, limit, w, c1, c2, D);
            return;
        }
        for (Eigen::Index d = 0; d < D; ++d) {
            const double r1 = r[2 * d], r2 = r[2 * d + 1];
            if (periodic[std::size_t(d)]) {
                const double xd = x_i[d];
                const double period = upper[d] - lower[d];
                double v = w * v_i[d] + c1 * r1 * detail::around(p_i[d] - xd, period) +
                           c2 * r2 * detail::around(best[d] - xd, period);
                v = std::clamp(v, -limit[d], limit[d]);
                v_i[d] = v;
                x_i[d] = detail::wrapped(xd + v, lower[d], period);
                continue;
            }
            move_coordinate(x_i[d], v_i[d], p_i[d], best[d], r1, r2, lower[d], upper[d], limit[d],
                            w, c1, c2);
        }
    };

    double w = settings_.inertia;
    while (!run.should_stop()) {
        if (settings_.asynchronous) {
            for (Eigen::Index i = 0; i < M && run.remaining_evaluations() > 0; ++i) {
                step(i, w);
                const Fitness fi = run.evaluate_one(column(MatrixView(X), i));
                if (fi < pf[std::size_t(i)]) {
                    pf[std::size_t(i)] = fi;
                    P.col(i) = X.col(i);
                    if (fi < global_f) {
                        global_f = fi;
                        global = X.col(i);
                    }
                }
            }
        } else {
            for (Eigen::Index i = 0; i < M; ++i)
                step(i, w);
            run.evaluate(X, f);
            for (Eigen::Index i = 0; i < M; ++i) {
                if (f[std::size_t(i)] < pf[std::size_t(i)]) {
                    pf[std::size_t(i)] = f[std::size_t(i)];
                    P.col(i) = X.col(i);
                }
            }
            g = detail::best_index(std::span<const Fitness>(pf));
            if (pf[std::size_t(g)] < global_f) {
                global_f = pf[std::size_t(g)];
                global = P.col(g);
            }
        }
        w *= settings_.inertia_damping;
        run.end_iteration();
    }
}

}  // namespace starling::algorithms
