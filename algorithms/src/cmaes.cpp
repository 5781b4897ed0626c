#include "starling/algorithms/cmaes.hpp"
#include "starling/core/vector_math.hpp"

#include "detail/population.hpp"

#include "starling/core/registry.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <utility>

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

// Strategy parameters for n coordinates and lambda offspring: Hansen (2016), table 1, positive
// weights only.
struct Strategy {
    Eigen::Index n, lambda, mu;
    Vector weights;  // recombination weights of the mu best, summing to 1
    double mueff, cs, ds, cc, c1, cmu, chi_n;
    std::uint64_t eigen_interval;  // generations between two eigendecompositions of C
    std::size_t history_length;    // best values TolFun looks back on
    Eigen::Index flat_rank;        // a value here equal to the best's: flat fitness
};

Strategy strategy_for(Eigen::Index n, Eigen::Index lambda) {
    const Eigen::Index mu = lambda / 2;
    const double dn = double(n);
    Vector weights(mu);
    for (Eigen::Index i = 0; i < mu; ++i)
        weights[i] =
            vector_math::log((double(lambda) + 1.0) / 2.0) - vector_math::log(double(i + 1));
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
    return {.n = n,
            .lambda = lambda,
            .mu = mu,
            .weights = std::move(weights),
            .mueff = mueff,
            .cs = cs,
            .ds = ds,
            .cc = cc,
            .c1 = c1,
            .cmu = cmu,
            .chi_n = chi_n,
            .eigen_interval = eigen_interval,
            .history_length = history_length,
            .flat_rank = flat_rank};
}

// One CMA-ES distribution from its start until it converges: its state, in unit-cube
// coordinates, the scratch space of its generations (allocated once), and the steps of one
// generation.
class Distribution {
  public:
    Distribution(Run& run, const Cmaes::Settings& settings, std::size_t lambda_size);

    // Samples lambda offspring, folds them into the box, evaluates and ranks them. False when
    // the budget ran out mid-generation.
    bool sample_and_evaluate();
    // Whether the best of the generation is finite (its ranking carries information).
    bool ranking_informative() const { return f_[order_[0]].informative(); }
    // A generation with nothing finite: only sigma changes.
    void adapt_step_without_ranking();
    // TolX as checked after a generation with nothing finite.
    bool step_below_tolerance() const {
        return sigma_ * C_.diagonal().cwiseSqrt().maxCoeff() < settings_.tolerance_x;
    }
    // Mean, evolution paths, covariance and step size from a generation with finite values.
    void update(std::uint64_t generation);
    // Every eigen_interval generations: B, scale and C^-1/2 from C. True when the decomposition
    // failed or C is too ill-conditioned to go on (ConditionCov).
    bool refresh_eigensystem(std::uint64_t generation);
    // TolX, TolFun, NoEffectAxis, NoEffectCoord (Hansen 2016, appendix B.3); also records the
    // generation's best for TolFun, so it runs once per updated generation.
    bool meets_stopping_criteria(std::uint64_t generation);

  private:
    Vector initial_mean();
    // The selected samples with finite values, and their weights renormalised (recombination
    // ignores infinite ones: their rank carries no information).
    Eigen::Index select_finite();
    void move_mean(Eigen::Index selected);
    // The evolution paths of sigma (ps) and of C (pc). Returns h_sigma: false when |ps| is so
    // long that pc is held back (it then decays only).
    bool update_paths(std::uint64_t generation);
    void update_covariance(Eigen::Index selected, bool h_sigma);
    void adapt_step_size();

    Run& run_;
    const Cmaes::Settings& settings_;
    const Bounds& box_;
    const Vector width_;
    Random& rng_;
    const Strategy s_;

    // State.
    Vector mean_;
    double sigma_;
    Vector ps_, pc_;
    Matrix C_, B_, inv_sqrt_C_;
    Vector scale_;  // square roots of C's eigenvalues
    Eigen::SelfAdjointEigenSolver<Matrix> solver_;
    bool seen_finite_ = false;
    std::deque<double> best_history_;

    // Scratch space of one generation.
    Matrix Z_, Y_, G_;
    std::vector<Fitness> f_;
    std::vector<std::size_t> order_;
    Vector old_mean_, y_w_, step_, step_weights_, spread_;
    double step_mueff_ = 0.0;
    double ps_norm_ = 0.0;
};

Distribution::Distribution(Run& run, const Cmaes::Settings& settings, std::size_t lambda_size)
    : run_(run),
      settings_(settings),
      box_(run.bounds()),
      width_(box_.upper - box_.lower),
      rng_(run.random()),
      s_(strategy_for(Eigen::Index(run.dimension()), Eigen::Index(lambda_size))),
      mean_(initial_mean()),
      sigma_(settings.sigma0),
      ps_(Vector::Zero(s_.n)),
      pc_(Vector::Zero(s_.n)),
      C_(Matrix::Identity(s_.n, s_.n)),
      B_(Matrix::Identity(s_.n, s_.n)),
      inv_sqrt_C_(Matrix::Identity(s_.n, s_.n)),
      scale_(Vector::Ones(s_.n)),
      solver_(s_.n),
      Z_(s_.n, s_.lambda),
      Y_(s_.n, s_.lambda),
      G_(s_.n, s_.lambda),
      f_(lambda_size),
      old_mean_(s_.n),
      y_w_(s_.n),
      step_(s_.n),
      step_weights_(s_.mu),
      spread_(s_.n) {}

Vector Distribution::initial_mean() {
    Vector mean(s_.n);
    if (settings_.random_start && run_.initializes_from_problem()) {
        Matrix start(s_.n, 1);
        run_.initialize(start);
        mean = ((start.col(0) - box_.lower).array() / width_.array()).matrix();
    } else {
        for (Eigen::Index d = 0; d < s_.n; ++d)
            mean[d] = settings_.random_start ? rng_.uniform() : 0.5;
    }
    return mean;
}

bool Distribution::sample_and_evaluate() {
    for (Eigen::Index k = 0; k < s_.lambda; ++k)
        for (Eigen::Index d = 0; d < s_.n; ++d)
            Z_(d, k) = rng_.normal();
    Y_.noalias() = B_ * scale_.asDiagonal() * Z_;
    for (Eigen::Index k = 0; k < s_.lambda; ++k)
        for (Eigen::Index d = 0; d < s_.n; ++d) {
            const double x = box_.lower[d] + width_[d] * fold(mean_[d] + sigma_ * Y_(d, k));
            G_(d, k) = std::clamp(x, box_.lower[d], box_.upper[d]);
        }
    const std::size_t evaluated = run_.evaluate(G_, f_);
    if (evaluated < std::size_t(s_.lambda)) return false;
    detail::rank_by_fitness(f_, order_);
    return true;
}

void Distribution::adapt_step_without_ranking() {
    // Nothing finite: the ranking is arbitrary and carries no information, so the mean, the
    // paths and C stay as they are. Before this distribution has seen a finite value the step
    // grows (flat-fitness rule) until the folded samples cover the box; after, the samples
    // overshot the feasible region and the step shrinks.
    const double factor = vector_math::exp(0.2 + s_.cs / s_.ds);
    sigma_ = seen_finite_ ? sigma_ / factor : std::min(sigma_ * factor, max_sigma);
}

void Distribution::update(std::uint64_t generation) {
    seen_finite_ = true;
    const Eigen::Index selected = select_finite();
    move_mean(selected);
    const bool h_sigma = update_paths(generation);
    update_covariance(selected, h_sigma);
    adapt_step_size();
}

Eigen::Index Distribution::select_finite() {
    Eigen::Index selected = 0;
    while (selected < s_.mu && f_[order_[std::size_t(selected)]].informative())
        ++selected;
    step_weights_.head(selected) = s_.weights.head(selected) / s_.weights.head(selected).sum();
    step_mueff_ = 1.0 / step_weights_.head(selected).squaredNorm();
    return selected;
}

void Distribution::move_mean(Eigen::Index selected) {
    old_mean_ = mean_;
    y_w_.setZero();
    for (Eigen::Index i = 0; i < selected; ++i)
        y_w_ += step_weights_[i] * Y_.col(Eigen::Index(order_[std::size_t(i)]));
    mean_ = old_mean_ + sigma_ * y_w_;
}

bool Distribution::update_paths(std::uint64_t generation) {
    const double cs = s_.cs, cc = s_.cc;
    ps_ = (1.0 - cs) * ps_ + std::sqrt(cs * (2.0 - cs) * step_mueff_) * (inv_sqrt_C_ * y_w_);
    ps_norm_ = ps_.norm();
    const bool h_sigma =
        ps_norm_ / std::sqrt(1.0 - vector_math::pow(1.0 - cs, 2.0 * double(generation + 1))) <
        (1.4 + 2.0 / (double(s_.n) + 1.0)) * s_.chi_n;
    pc_ = (1.0 - cc) * pc_;
    if (h_sigma) pc_ += std::sqrt(cc * (2.0 - cc) * step_mueff_) * y_w_;
    return h_sigma;
}

void Distribution::update_covariance(Eigen::Index selected, bool h_sigma) {
    const double stall = h_sigma ? 0.0 : s_.c1 * s_.cc * (2.0 - s_.cc);
    C_ *= 1.0 - s_.c1 - s_.cmu + stall;
    C_.noalias() += s_.c1 * pc_ * pc_.transpose();
    for (Eigen::Index i = 0; i < selected; ++i) {
        const auto y = Y_.col(Eigen::Index(order_[std::size_t(i)]));
        C_.noalias() += (s_.cmu * step_weights_[i]) * y * y.transpose();
    }
}

void Distribution::adapt_step_size() {
    sigma_ *= vector_math::exp(std::min(1.0, (s_.cs / s_.ds) * (ps_norm_ / s_.chi_n - 1.0)));
    const Fitness& best = f_[order_[0]];
    if (best == f_[order_[std::size_t(s_.flat_rank)]])
        sigma_ *= vector_math::exp(0.2 + s_.cs / s_.ds);
    sigma_ = std::min(sigma_, max_sigma);
}

bool Distribution::refresh_eigensystem(std::uint64_t generation) {
    if ((generation + 1) % s_.eigen_interval != 0) return false;
    // C is exactly symmetric: every update adds products y_i y_j and y_j y_i alike.
    solver_.compute(C_);
    if (solver_.info() != Eigen::Success || !solver_.eigenvalues().allFinite()) return true;
    const double largest = solver_.eigenvalues().maxCoeff();
    scale_ = solver_.eigenvalues().cwiseMax(largest / max_condition).cwiseSqrt();
    B_ = solver_.eigenvectors();
    inv_sqrt_C_.noalias() = B_ * scale_.cwiseInverse().asDiagonal() * B_.transpose();
    return !(largest > 0.0) || solver_.eigenvalues().minCoeff() * max_condition < largest;
}

bool Distribution::meets_stopping_criteria(std::uint64_t generation) {
    bool converged = false;
    spread_ = C_.diagonal().cwiseSqrt();
    if (sigma_ * std::max(pc_.cwiseAbs().maxCoeff(), spread_.maxCoeff()) < settings_.tolerance_x)
        converged = true;  // TolX
    // TolFun looks at costs, so only at generations that are feasible throughout (tier 0 of
    // the constraint rule); an infeasible best enters the history as +inf.
    const double infinity = std::numeric_limits<double>::infinity();
    const Fitness& best = f_[order_[0]];
    const Fitness& worst = f_[order_.back()];
    best_history_.push_back(best.tier == 0 ? best.value : infinity);
    if (best_history_.size() > s_.history_length) best_history_.pop_front();
    if (best_history_.size() == s_.history_length && worst.tier == 0 && worst.informative()) {
        const auto [lo, hi] = std::minmax_element(best_history_.begin(), best_history_.end());
        const double range = std::max(*hi, worst.value) - std::min(*lo, best.value);
        if (std::isfinite(*hi) && range < settings_.tolerance_fun) converged = true;  // TolFun
    }
    const Eigen::Index axis = Eigen::Index(generation % std::uint64_t(s_.n));
    step_ = mean_ + 0.1 * sigma_ * scale_[axis] * B_.col(axis);
    if ((step_.array() == mean_.array()).all()) converged = true;  // NoEffectAxis
    if (((mean_ + 0.2 * sigma_ * spread_).array() == mean_.array()).any())
        converged = true;  // NoEffectCoord
    return converged;
}

// One CMA-ES from a fresh distribution with `lambda` offspring, until it converges (by one of
// the stopping criteria in cmaes.hpp) or the run stops.
Outcome evolve(Run& run, const Cmaes::Settings& settings, std::size_t lambda, bool& initialized) {
    Distribution distribution(run, settings, lambda);
    for (std::uint64_t generation = 0;; ++generation) {
        if (!distribution.sample_and_evaluate()) {  // the budget ran out mid-generation
            end_generation(run, initialized);
            return Outcome::run_stopped;
        }
        if (!distribution.ranking_informative()) {
            distribution.adapt_step_without_ranking();
            end_generation(run, initialized);
            if (run.should_stop()) return Outcome::run_stopped;
            if (distribution.step_below_tolerance()) return Outcome::converged;  // TolX
            continue;
        }
        distribution.update(generation);
        // Both checks run every generation: the second records the best for TolFun.
        const bool degenerate = distribution.refresh_eigensystem(generation);
        const bool converged = distribution.meets_stopping_criteria(generation);
        end_generation(run, initialized);
        if (run.should_stop()) return Outcome::run_stopped;
        if (degenerate || converged) return Outcome::converged;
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

Cmaes::Settings::Settings() : Settings(default_parameters({"cmaes", "", Cmaes::parameters()})) {}

Cmaes::Settings::Settings(const ParameterSet& p)
    : population(std::size_t(p.integer("population"))),
      sigma0(p.real("sigma0")),
      random_start(p.text("initial_mean") == "random"),
      ipop(p.text("restarts") == "ipop"),
      max_restarts(std::size_t(p.integer("max_restarts"))),
      population_growth(p.real("population_growth")),
      tolerance_x(p.real("tolerance_x")),
      tolerance_fun(p.real("tolerance_fun")) {}

void Cmaes::optimize(Run& run) const {
    detail::require_coordinates(run, "cmaes");
    const double n = double(run.dimension());
    const std::size_t default_lambda = 4 + std::size_t(std::floor(3.0 * vector_math::log(n)));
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
