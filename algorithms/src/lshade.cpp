#include "starling/algorithms/lshade.hpp"

#include "detail/population.hpp"
#include "detail/run_length.hpp"

#include "starling/core/registry.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace starling::algorithms {

namespace {

constexpr double terminal_cr = -1.0;  // the paper's "terminal value": CR = 0 from then on

// The weighted Lehmer mean sum(w s^2) / sum(w s) of the successful values, weights from the
// improvements. Infinite improvements (over an infinite parent) outweigh every finite one and
// share the weight equally.
double lehmer_mean(const std::vector<double>& values, const std::vector<double>& improvements) {
    bool any_infinite = false;
    for (double d : improvements)
        any_infinite = any_infinite || std::isinf(d);
    double num = 0.0, den = 0.0;
    for (std::size_t k = 0; k < values.size(); ++k) {
        const double w = any_infinite ? (std::isinf(improvements[k]) ? 1.0 : 0.0) : improvements[k];
        num += w * values[k] * values[k];
        den += w * values[k];
    }
    return den > 0.0 ? num / den : 0.0;
}

// How much a successful trial improved on its parent, the weight of its CR and F: the drop in
// value within one tier of the constraint rule, infinite across tiers (an infeasible parent
// replaced by a feasible trial) as across an infinite parent.
double improvement_of(const Fitness& parent, const Fitness& trial) {
    if (parent.tier != trial.tier) return std::numeric_limits<double>::infinity();
    return parent.value - trial.value;
}

}  // namespace

std::vector<ParameterSpec> Lshade::parameters() {
    return {
        integer_parameter("initial_population", 0, 0, 1e7,
                          "population at the start; 0: 18 x dimension (Tanabe & Fukunaga)"),
        integer_parameter("min_population", 4, 4, 1e7, "population at the end of the run"),
        integer_parameter("memory_size", 6, 1, 1e6, "success-history memory cells (H)"),
        real_parameter("archive_rate", 2.6, 0.0, 100.0,
                       "archive size as a multiple of the population"),
        real_parameter("p_best", 0.11, 0.0, 1.0,
                       "current-to-pbest picks among the best max(2, round(p_best x N))"),
    };
}

Lshade::Lshade(Settings settings) : settings_(settings) {
    if (settings_.min_population < 4) throw Error("lshade: min_population must be at least 4");
    if (settings_.initial_population && settings_.initial_population < settings_.min_population)
        throw Error(fmt::format("lshade: initial_population ({}) is below min_population ({})",
                                settings_.initial_population, settings_.min_population));
    if (settings_.memory_size < 1) throw Error("lshade: memory_size must be at least 1");
}

Lshade::Settings::Settings() : Settings(default_parameters({"lshade", "", Lshade::parameters()})) {}

Lshade::Settings::Settings(const ParameterSet& p)
    : initial_population(std::size_t(p.integer("initial_population"))),
      min_population(std::size_t(p.integer("min_population"))),
      memory_size(std::size_t(p.integer("memory_size"))),
      archive_rate(p.real("archive_rate")),
      p_best(p.real("p_best")) {}

namespace {

// One run's population, external archive and success-history memory. Each member function is
// one phase of a generation (see Lshade::optimize), drawing its random numbers in the order the
// generation calls them.
class Generations {
  public:
    // Takes the evaluated initial population; call after run.end_initialization().
    Generations(Run& run, const Lshade::Settings& settings, Matrix X, std::vector<Fitness> f);

    // Linear population size reduction, from the share of the run used so far: keeps the best,
    // trims the archive to match.
    void reduce_population();
    // Draws each individual's CR and F from the memory and builds its current-to-pbest/1/bin
    // trial.
    void build_trials();
    // Evaluates the trials as one batch; returns how many were evaluated.
    std::size_t evaluate_trials();
    // Each trial no worse than its parent replaces it (the parent goes to the archive); the
    // successful CR and F are kept with their improvements.
    void select(std::size_t evaluated);
    // One memory cell (in turn) becomes the weighted Lehmer mean of the successes.
    void update_memory();

  private:
    std::size_t archive_capacity(std::size_t n) const {
        return std::size_t(std::llround(settings_.archive_rate * double(n)));
    }

    Run& run_;
    const Lshade::Settings& settings_;
    Random& rng_;
    const Bounds& box_;
    const Eigen::Index D_;
    const std::size_t initial_size_, min_size_, H_;
    const detail::RunLength length_;
    Matrix X_;
    std::vector<Fitness> f_;
    std::size_t N_;
    Matrix trials_;
    std::vector<Fitness> trial_f_;
    Matrix archive_;
    std::size_t archived_ = 0;
    std::vector<double> memory_cr_, memory_f_;
    std::size_t memory_position_ = 0;
    std::vector<double> cr_, F_;
    std::vector<double> success_cr_, success_f_, improvement_;
    std::vector<std::size_t> order_;
};

Generations::Generations(Run& run, const Lshade::Settings& settings, Matrix X,
                         std::vector<Fitness> f)
    : run_(run),
      settings_(settings),
      rng_(run.random()),
      box_(run.bounds()),
      D_(Eigen::Index(run.dimension())),
      initial_size_(std::size_t(X.cols())),
      min_size_(settings.min_population),
      H_(settings.memory_size),
      length_(run, 10000 * std::uint64_t(D_)),
      X_(std::move(X)),
      f_(std::move(f)),
      N_(initial_size_),
      trials_(D_, Eigen::Index(initial_size_)),
      trial_f_(initial_size_),
      archive_(D_, Eigen::Index(std::max<std::size_t>(archive_capacity(initial_size_), 1))),
      memory_cr_(H_, 0.5),
      memory_f_(H_, 0.5),
      cr_(initial_size_),
      F_(initial_size_) {
    success_cr_.reserve(initial_size_);
    success_f_.reserve(initial_size_);
    improvement_.reserve(initial_size_);
}

void Generations::reduce_population() {
    const double fraction = length_.fraction(run_);
    const auto target_size = std::size_t(std::llround(
        double(initial_size_) + (double(min_size_) - double(initial_size_)) * fraction));
    const std::size_t next_size = std::clamp(target_size, min_size_, N_);
    if (next_size >= N_) return;
    detail::rank_by_fitness(std::span<const Fitness>(f_).first(N_), order_, rng_);
    for (std::size_t j = 0; j < next_size; ++j) {
        trials_.col(Eigen::Index(j)) = X_.col(Eigen::Index(order_[j]));
        trial_f_[j] = f_[order_[j]];
    }
    std::swap(X_, trials_);
    std::swap(f_, trial_f_);
    N_ = next_size;
    while (archived_ > archive_capacity(N_)) {
        const std::size_t victim = std::size_t(rng_.below(archived_));
        archive_.col(Eigen::Index(victim)) = archive_.col(Eigen::Index(archived_ - 1));
        --archived_;
    }
}

void Generations::build_trials() {
    detail::rank_by_fitness(std::span<const Fitness>(f_).first(N_), order_, rng_);
    const std::size_t p_count = std::min(
        N_, std::max<std::size_t>(2, std::size_t(std::llround(settings_.p_best * double(N_)))));
    for (std::size_t i = 0; i < N_; ++i) {
        const std::size_t cell = std::size_t(rng_.below(H_));
        cr_[i] = memory_cr_[cell] == terminal_cr
                     ? 0.0
                     : std::clamp(rng_.normal(memory_cr_[cell], 0.1), 0.0, 1.0);
        double Fi;
        do
            Fi = rng_.cauchy(memory_f_[cell], 0.1);
        while (!(Fi > 0.0));
        F_[i] = std::min(Fi, 1.0);

        const auto ii = Eigen::Index(i);
        const auto best = Eigen::Index(order_[std::size_t(rng_.below(p_count))]);
        const auto r1 = Eigen::Index(detail::other_index(rng_, N_, i));
        std::size_t r2;
        do
            r2 = std::size_t(rng_.below(N_ + archived_));
        while (r2 == i || r2 == std::size_t(r1));
        const auto second = [&](Eigen::Index d) {
            return r2 < N_ ? X_(d, Eigen::Index(r2)) : archive_(d, Eigen::Index(r2 - N_));
        };
        const auto forced = Eigen::Index(rng_.below(std::uint64_t(D_)));
        for (Eigen::Index d = 0; d < D_; ++d) {
            double v = X_(d, ii);
            if (d == forced || rng_.uniform() < cr_[i]) {
                v = X_(d, ii) + F_[i] * (X_(d, best) - X_(d, ii)) + F_[i] * (X_(d, r1) - second(d));
                if (v < box_.lower[d])
                    v = 0.5 * (box_.lower[d] + X_(d, ii));
                else if (v > box_.upper[d])
                    v = 0.5 * (box_.upper[d] + X_(d, ii));
            }
            trials_(d, ii) = v;
        }
    }
}

std::size_t Generations::evaluate_trials() {
    return run_.evaluate(trials_.leftCols(Eigen::Index(N_)),
                         std::span<Fitness>(trial_f_).first(N_));
}

void Generations::select(std::size_t evaluated) {
    success_cr_.clear();
    success_f_.clear();
    improvement_.clear();
    const std::size_t capacity = archive_capacity(N_);
    for (std::size_t i = 0; i < evaluated; ++i) {
        if (trial_f_[i] < f_[i]) {
            if (capacity > 0) {  // the replaced parent goes to the archive
                const std::size_t slot =
                    archived_ < capacity ? archived_++ : std::size_t(rng_.below(archived_));
                archive_.col(Eigen::Index(slot)) = X_.col(Eigen::Index(i));
            }
            success_cr_.push_back(cr_[i]);
            success_f_.push_back(F_[i]);
            improvement_.push_back(improvement_of(f_[i], trial_f_[i]));
        }
        // No worse replaces, but +inf never replaces +inf (see lshade.hpp).
        if (trial_f_[i] < f_[i] || (trial_f_[i] == f_[i] && f_[i].informative())) {
            f_[i] = trial_f_[i];
            X_.col(Eigen::Index(i)) = trials_.col(Eigen::Index(i));
        }
    }
}

void Generations::update_memory() {
    if (success_f_.empty()) return;
    const double largest_cr = *std::max_element(success_cr_.begin(), success_cr_.end());
    memory_cr_[memory_position_] = memory_cr_[memory_position_] == terminal_cr || largest_cr == 0.0
                                       ? terminal_cr
                                       : lehmer_mean(success_cr_, improvement_);
    memory_f_[memory_position_] = lehmer_mean(success_f_, improvement_);
    memory_position_ = (memory_position_ + 1) % H_;
}

}  // namespace

void Lshade::optimize(Run& run) const {
    detail::require_coordinates(run, "lshade");
    const auto D = Eigen::Index(run.dimension());
    const std::size_t initial_size =
        std::max(settings_.min_population,
                 settings_.initial_population ? settings_.initial_population : 18 * std::size_t(D));
    Matrix X(D, Eigen::Index(initial_size));
    run.initialize(X);
    std::vector<Fitness> f(initial_size, Run::worst());
    run.evaluate(X, f);
    run.end_initialization();

    Generations generations(run, settings_, std::move(X), std::move(f));
    while (!run.should_stop()) {
        generations.reduce_population();
        generations.build_trials();
        generations.select(generations.evaluate_trials());
        generations.update_memory();
        run.end_iteration();
    }
}

}  // namespace starling::algorithms
