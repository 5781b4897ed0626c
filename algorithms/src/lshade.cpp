#include "starling/algorithms/lshade.hpp"

#include "detail/population.hpp"
#include "detail/run_length.hpp"

#include "starling/registry.hpp"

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

void Lshade::optimize(Run& run) const {
    detail::require_coordinates(run, "lshade");
    const auto D = Eigen::Index(run.dimension());
    const Bounds& box = run.bounds();
    Random& rng = run.random();
    const std::size_t initial_size =
        std::max(settings_.min_population,
                 settings_.initial_population ? settings_.initial_population : 18 * std::size_t(D));
    const std::size_t min_size = settings_.min_population;
    const std::size_t H = settings_.memory_size;
    auto archive_capacity = [&](std::size_t n) {
        return std::size_t(std::llround(settings_.archive_rate * double(n)));
    };

    Matrix X(D, Eigen::Index(initial_size));
    run.initialize(X);
    std::vector<Fitness> f(initial_size, Run::worst());
    run.evaluate(X, f);
    run.end_initialization();
    const detail::RunLength length(run, 10000 * std::uint64_t(D));

    std::size_t N = initial_size;
    Matrix trials(D, Eigen::Index(initial_size));
    std::vector<Fitness> trial_f(initial_size);
    Matrix archive(D, Eigen::Index(std::max<std::size_t>(archive_capacity(initial_size), 1)));
    std::size_t archived = 0;
    std::vector<double> memory_cr(H, 0.5), memory_f(H, 0.5);
    std::size_t memory_position = 0;
    std::vector<double> cr(initial_size), F(initial_size);
    std::vector<double> success_cr, success_f, improvement;
    success_cr.reserve(initial_size);
    success_f.reserve(initial_size);
    improvement.reserve(initial_size);
    std::vector<std::size_t> order;

    while (!run.should_stop()) {
        // Linear population size reduction, before each generation from the share of the run
        // used so far: keep the best, trim the archive to match.
        const double fraction = length.fraction(run);
        const auto target_size = std::size_t(std::llround(
            double(initial_size) + (double(min_size) - double(initial_size)) * fraction));
        const std::size_t next_size = std::clamp(target_size, min_size, N);
        if (next_size < N) {
            detail::rank_by_fitness(std::span<const Fitness>(f).first(N), order, rng);
            for (std::size_t j = 0; j < next_size; ++j) {
                trials.col(Eigen::Index(j)) = X.col(Eigen::Index(order[j]));
                trial_f[j] = f[order[j]];
            }
            std::swap(X, trials);
            std::swap(f, trial_f);
            N = next_size;
            while (archived > archive_capacity(N)) {
                const std::size_t victim = std::size_t(rng.below(archived));
                archive.col(Eigen::Index(victim)) = archive.col(Eigen::Index(archived - 1));
                --archived;
            }
        }
        detail::rank_by_fitness(std::span<const Fitness>(f).first(N), order, rng);
        const std::size_t p_count = std::min(
            N, std::max<std::size_t>(2, std::size_t(std::llround(settings_.p_best * double(N)))));

        for (std::size_t i = 0; i < N; ++i) {
            const std::size_t cell = std::size_t(rng.below(H));
            cr[i] = memory_cr[cell] == terminal_cr
                        ? 0.0
                        : std::clamp(rng.normal(memory_cr[cell], 0.1), 0.0, 1.0);
            double Fi;
            do
                Fi = rng.cauchy(memory_f[cell], 0.1);
            while (!(Fi > 0.0));
            F[i] = std::min(Fi, 1.0);

            const auto ii = Eigen::Index(i);
            const auto best = Eigen::Index(order[std::size_t(rng.below(p_count))]);
            const auto r1 = Eigen::Index(detail::other_index(rng, N, i));
            std::size_t r2;
            do
                r2 = std::size_t(rng.below(N + archived));
            while (r2 == i || r2 == std::size_t(r1));
            const auto second = [&](Eigen::Index d) {
                return r2 < N ? X(d, Eigen::Index(r2)) : archive(d, Eigen::Index(r2 - N));
            };
            const auto forced = Eigen::Index(rng.below(std::uint64_t(D)));
            for (Eigen::Index d = 0; d < D; ++d) {
                double v = X(d, ii);
                if (d == forced || rng.uniform() < cr[i]) {
                    v = X(d, ii) + F[i] * (X(d, best) - X(d, ii)) + F[i] * (X(d, r1) - second(d));
                    if (v < box.lower[d])
                        v = 0.5 * (box.lower[d] + X(d, ii));
                    else if (v > box.upper[d])
                        v = 0.5 * (box.upper[d] + X(d, ii));
                }
                trials(d, ii) = v;
            }
        }
        const std::size_t evaluated =
            run.evaluate(trials.leftCols(Eigen::Index(N)), std::span<Fitness>(trial_f).first(N));

        success_cr.clear();
        success_f.clear();
        improvement.clear();
        const std::size_t capacity = archive_capacity(N);
        for (std::size_t i = 0; i < evaluated; ++i) {
            if (trial_f[i] < f[i]) {
                if (capacity > 0) {  // the replaced parent goes to the archive
                    const std::size_t slot =
                        archived < capacity ? archived++ : std::size_t(rng.below(archived));
                    archive.col(Eigen::Index(slot)) = X.col(Eigen::Index(i));
                }
                success_cr.push_back(cr[i]);
                success_f.push_back(F[i]);
                improvement.push_back(improvement_of(f[i], trial_f[i]));
            }
            // No worse replaces, but +inf never replaces +inf (see lshade.hpp).
            if (trial_f[i] < f[i] || (trial_f[i] == f[i] && f[i].informative())) {
                f[i] = trial_f[i];
                X.col(Eigen::Index(i)) = trials.col(Eigen::Index(i));
            }
        }
        if (!success_f.empty()) {
            const double largest_cr = *std::max_element(success_cr.begin(), success_cr.end());
            memory_cr[memory_position] =
                memory_cr[memory_position] == terminal_cr || largest_cr == 0.0
                    ? terminal_cr
                    : lehmer_mean(success_cr, improvement);
            memory_f[memory_position] = lehmer_mean(success_f, improvement);
            memory_position = (memory_position + 1) % H;
        }

        run.end_iteration();
    }
}

}  // namespace starling::algorithms
