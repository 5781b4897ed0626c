#include "starling/algorithms/cmaes.hpp"

#include "detail/population.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <deque>
#include <limits>

namespace starling::algorithms {

namespace {

constexpr double max_sigma = 2.0;  // unit-cube widths: folded samples are then near uniform
constexpr double max_condition = 1e14;

// Reflects a unit-cube coordinate into [0, 1]: a triangle wave of period 2.
double fold(double y) {
    if (!std::isfinite(y)) return 0.5;
    double t = std::fmod(y, 2.0);
    if (t < 0.0) t += 2.0;
    return t <= 1.0 ? t : 2.0 - t;
}

enum class Outcome { converged, run_stopped };

// Ends a generation: the very first one is the run's initial population (iteration 0).
void end_generation(Run& run, bool& initialized) {
    if (initialized) {
        run.end_iteration();
    } else {
        run.end_initialization();
        initialized = true;
    }
}

// One CMA-ES from a fresh distribution with `lambda` offspring, until it converges (by one of
// the stopping criteria in cmaes.hpp) or the run stops.
Outcome evolve(Run& run, const Cmaes::Settings& settings, std::size_t lambda_size,
               bool& initialized) {
    const auto n = Eigen::Index(run.dimension());
    const auto lambda = Eigen::Index(lambda_size);
    const Eigen::Index mu = lambda / 2;
    const Bounds& box = run.bounds();
    const Vector width = box.upper - box.lower;
    Random& rng = run.random();
    const double dn = double(n);

    // Strategy parameters: Hansen (2016), table 1, positive weights only.
    Vector weights(mu);
    for (Eigen::Index i = 0; i < mu; ++i)
        weights[i] = std::log((double(lambda) + 1.0) / 2.0) - std::log(double(i + 1));
    weights /= weights.sum();
    const double mueff = 1.0 / weights.squaredNorm();
    const double cs = (mueff + 2.0) / (dn + mueff + 5.0);
    const double ds = 1.0 + 2.0 * std::max(0.0, std::sqrt((mueff - 1.0) / (dn + 1.0)) - 1.0) + cs;
    const double cc = (4.0 + mueff / dn) / (dn + 4.0 + 2.0 * mueff / dn);
    const double alpha_cov = 2.0;
    const double c1 = alpha_cov / ((dn + 1.3) * (dn + 1.3) + mueff);
    const double cmu = std::min(1.0 - c1, alpha_cov * (mueff - 2.0 + 1.0 / mueff) /
                                              ((dn + 2.0) * (dn + 2.0) + alpha_cov * mueff / 2.0));
    const double chi_n = std::sqrt(dn) * (1.0 - 1.0 / (4.0 * dn) + 1.0 / (21.0 * dn * dn));
    const auto eigen_interval =
        std::max<std::uint64_t>(1, std::uint64_t(1.0 / (10.0 * dn * (c1 + cmu))));
    const std::size_t history_length = 10 + std::size_t(std::ceil(30.0 * dn / double(lambda)));
    const auto flat_rank =
        std::min<Eigen::Index>(lambda - 1, Eigen::Index(std::ceil(0.7 * double(lambda))) - 1);

    // State, in unit-cube coordinates.
    Vector mean(n);
    if (settings.random_start && run.initializes_from_problem()) {
        Matrix start(n, 1);
        run.initialize(start);
        mean = ((start.col(0) - box.lower).array() / width.array()).matrix();
    } else {
        for (Eigen::Index d = 0; d < n; ++d)
            mean[d] = settings.random_start ? rng.uniform() : 0.5;
    }
    double sigma = settings.sigma0;
    Vector ps = Vector::Zero(n), pc = Vector::Zero(n);
    Matrix C = Matrix::Identity(n, n), B = Matrix::Identity(n, n),
           inv_sqrt_C = Matrix::Identity(n, n);
    Vector scale = Vector::Ones(n);  // square roots of C's eigenvalues
    Eigen::SelfAdjointEigenSolver<Matrix> solver(n);

    Matrix Z(n, lambda), Y(n, lambda), G(n, lambda);
    std::vector<Fitness> f(lambda_size);
    std::vector<std::size_t> order;
    Vector old_mean(n), y_w(n), step(n), step_weights(mu);
    bool seen_finite = false;
    std::deque<double> best_history;

    for (std::uint64_t generation = 0;; ++generation) {
        // Sample, fold into the box, evaluate.
        for (Eigen::Index k = 0; k < lambda; ++k)
            for (Eigen::Index d = 0; d < n; ++d)
                Z(d, k) = rng.normal();
        Y.noalias() = B * scale.asDiagonal() * Z;
        for (Eigen::Index k = 0; k < lambda; ++k)
            for (Eigen::Index d = 0; d < n; ++d) {
                const double x = box.lower[d] + width[d] * fold(mean[d] + sigma * Y(d, k));
                G(d, k) = std::clamp(x, box.lower[d], box.upper[d]);
            }
        const std::size_t evaluated = run.evaluate(G, f);
        if (evaluated < std::size_t(lambda)) {  // the budget ran out mid-generation
            end_generation(run, initialized);
            return Outcome::run_stopped;
        }
        detail::rank_by_fitness(f, order);
        if (!f[order[0]].informative()) {
            // Nothing finite: the ranking is arbitrary and carries no information, so the
            // mean, the paths and C stay as they are. Before this distribution has seen a
            // finite value the step grows (flat-fitness rule) until the folded samples cover
            // the box; after, the samples overshot the feasible region and the step shrinks.
            const double factor = std::exp(0.2 + cs / ds);
            sigma = seen_finite ? sigma / factor : std::min(sigma * factor, max_sigma);
            end_generation(run, initialized);
            if (run.should_stop()) return Outcome::run_stopped;
            if (sigma * C.diagonal().cwiseSqrt().maxCoeff() < settings.tolerance_x)
                return Outcome::converged;  // TolX
            continue;
        }
        seen_finite = true;

        // Mean, evolution paths, covariance, step size. Recombination uses the selected
        // samples with finite values only (an infinite one carries no ranking information),
        // their weights renormalised.
        Eigen::Index selected = 0;
        while (selected < mu && f[order[std::size_t(selected)]].informative())
            ++selected;
        step_weights.head(selected) = weights.head(selected) / weights.head(selected).sum();
        const double step_mueff = 1.0 / step_weights.head(selected).squaredNorm();
        old_mean = mean;
        y_w.setZero();
        for (Eigen::Index i = 0; i < selected; ++i)
            y_w += step_weights[i] * Y.col(Eigen::Index(order[std::size_t(i)]));
        mean = old_mean + sigma * y_w;
        ps = (1.0 - cs) * ps + std::sqrt(cs * (2.0 - cs) * step_mueff) * (inv_sqrt_C * y_w);
        const double ps_norm = ps.norm();
        const bool h_sigma =
            ps_norm / std::sqrt(1.0 - std::pow(1.0 - cs, 2.0 * double(generation + 1))) <
            (1.4 + 2.0 / (dn + 1.0)) * chi_n;
        pc = (1.0 - cc) * pc;
        if (h_sigma) pc += std::sqrt(cc * (2.0 - cc) * step_mueff) * y_w;
        const double stall = h_sigma ? 0.0 : c1 * cc * (2.0 - cc);
        C *= 1.0 - c1 - cmu + stall;
        C.noalias() += c1 * pc * pc.transpose();
        for (Eigen::Index i = 0; i < selected; ++i) {
            const auto y = Y.col(Eigen::Index(order[std::size_t(i)]));
            C.noalias() += (cmu * step_weights[i]) * y * y.transpose();
        }
        sigma *= std::exp(std::min(1.0, (cs / ds) * (ps_norm / chi_n - 1.0)));
        const Fitness& best = f[order[0]];
        if (best == f[order[std::size_t(flat_rank)]]) sigma *= std::exp(0.2 + cs / ds);
        sigma = std::min(sigma, max_sigma);

        bool converged = false;
        if ((generation + 1) % eigen_interval == 0) {
            // C is exactly symmetric: every update adds products y_i y_j and y_j y_i alike.
            solver.compute(C);
            if (solver.info() != Eigen::Success || !solver.eigenvalues().allFinite()) {
                converged = true;
            } else {
                const double largest = solver.eigenvalues().maxCoeff();
                scale = solver.eigenvalues().cwiseMax(largest / max_condition).cwiseSqrt();
                B = solver.eigenvectors();
                inv_sqrt_C.noalias() = B * scale.cwiseInverse().asDiagonal() * B.transpose();
                if (!(largest > 0.0) || solver.eigenvalues().minCoeff() * max_condition < largest)
                    converged = true;  // ConditionCov
            }
        }

        // Stopping criteria of one distribution (Hansen 2016, appendix B.3).
        const Vector spread = C.diagonal().cwiseSqrt();
        if (sigma * std::max(pc.cwiseAbs().maxCoeff(), spread.maxCoeff()) < settings.tolerance_x)
            converged = true;  // TolX
        // TolFun looks at costs, so only at generations that are feasible throughout (tier 0 of
        // the constraint rule); an infeasible best enters the history as +inf.
        const double infinity = std::numeric_limits<double>::infinity();
        const Fitness& worst = f[order.back()];
        best_history.push_back(best.tier == 0 ? best.value : infinity);
        if (best_history.size() > history_length) best_history.pop_front();
        if (best_history.size() == history_length && worst.tier == 0 && worst.informative()) {
            const auto [lo, hi] = std::minmax_element(best_history.begin(), best_history.end());
            const double range = std::max(*hi, worst.value) - std::min(*lo, best.value);
            if (std::isfinite(*hi) && range < settings.tolerance_fun) converged = true;  // TolFun
        }
        const Eigen::Index axis = Eigen::Index(generation % std::uint64_t(n));
        step = mean + 0.1 * sigma * scale[axis] * B.col(axis);
        if ((step.array() == mean.array()).all()) converged = true;  // NoEffectAxis
        if (((mean + 0.2 * sigma * spread).array() == mean.array()).any())
            converged = true;  // NoEffectCoord

        end_generation(run, initialized);
        if (run.should_stop()) return Outcome::run_stopped;
        if (converged) return Outcome::converged;
    }
}

}  // namespace

std::vector<ParameterSpec> Cmaes::parameters() {
    return {
        integer_parameter("population", 0, 0, 1e7,
                          "offspring per generation (lambda); 0: 4 + floor(3 ln dimension)"),
        real_parameter("sigma0", 0.3, 1e-12, 10.0,
                       "initial step size as a fraction of each coordinate's range"),
        choice_parameter("initial_mean", "random", {"random", "centre"},
                         "initial mean: uniform in the box, or its centre"),
        choice_parameter("restarts", "none", {"none", "ipop"},
                         "none: stop when converged; ipop: restart with a larger population"),
        integer_parameter("max_restarts", 9, 0, 1e6, "largest number of IPOP restarts"),
        real_parameter("population_growth", 2.0, 1.0, 10.0,
                       "IPOP: lambda is multiplied by this at every restart"),
        real_parameter("tolerance_x", 1e-12, 0.0, 1.0,
                       "TolX, in fractions of the coordinates' ranges"),
        real_parameter("tolerance_fun", 1e-12, 0.0, {}, "TolFun, in fitness units"),
    };
}

Cmaes::Cmaes(Settings settings) : settings_(settings) {
    if (settings_.population == 1)
        throw Error("cmaes: population (lambda) must be 0 or at least 2");
}

Cmaes::Cmaes(const ParameterSet& p)
    : Cmaes(Settings{std::size_t(p.integer("population")), p.real("sigma0"),
                     p.text("initial_mean") == "random", p.text("restarts") == "ipop",
                     std::size_t(p.integer("max_restarts")), p.real("population_growth"),
                     p.real("tolerance_x"), p.real("tolerance_fun")}) {}

void Cmaes::optimize(Run& run) const {
    detail::require_coordinates(run, "cmaes");
    const double n = double(run.dimension());
    const std::size_t default_lambda = 4 + std::size_t(std::floor(3.0 * std::log(n)));
    double lambda = double(settings_.population ? settings_.population : default_lambda);
    // The first generation is the run's initial population (iteration 0); restarts go on
    // counting iterations.
    bool initialized = false;
    for (std::size_t restart = 0; !run.should_stop(); ++restart) {
        if (evolve(run, settings_, std::size_t(std::llround(lambda)), initialized) ==
            Outcome::run_stopped)
            return;
        if (!settings_.ipop || restart >= settings_.max_restarts) {
            run.stop_by_optimizer();
            return;
        }
        lambda *= settings_.population_growth;
    }
}

}  // namespace starling::algorithms
