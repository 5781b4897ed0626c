#include "starling/algorithms/abc.hpp"

#include "detail/population.hpp"

#include "starling/core/registry.hpp"

#include <cmath>
#include <limits>

namespace starling::algorithms {

namespace {

// Karaboga's fitness of a cost: larger is better, 0 for an infinite cost.
double food_quality(double cost) {
    if (cost >= 0.0) return std::isinf(cost) ? 0.0 : 1.0 / (1.0 + cost);
    return 1.0 + std::abs(cost);  // a cost of -inf gives +inf; handled by the roulette
}

// The onlookers' roulette weights. Without infeasible sources under Deb's rules, Karaboga's
// food quality of each source's value (its cost, or its penalised cost under death and
// penalty). With some, the constrained ABC of Karaboga & Akay (2011): a feasible source weighs
// 0.5 + 0.5 q / sum(q), an infeasible one 0.5 (1 - v / sum(v)), so feasible sources are always
// preferred and the least violating of the others next.
void roulette_weights(const std::vector<Fitness>& f, std::vector<double>& weight) {
    double quality_sum = 0.0, violation_sum = 0.0;
    bool any_infeasible = false;
    for (const Fitness& x : f) {
        if (x.tier == 0) {
            quality_sum += food_quality(x.value);
        } else {
            any_infeasible = true;
            violation_sum += x.value;
        }
    }
    for (std::size_t i = 0; i < f.size(); ++i) {
        if (!any_infeasible) {
            weight[i] = food_quality(f[i].value);
        } else if (f[i].tier == 0) {
            weight[i] =
                0.5 + (quality_sum > 0.0 ? 0.5 * food_quality(f[i].value) / quality_sum : 0.0);
        } else {
            const double share = violation_sum > 0.0 && std::isfinite(violation_sum)
                                     ? f[i].value / violation_sum
                                     : 1.0;
            weight[i] = 0.5 * (1.0 - std::min(share, 1.0));
        }
    }
}

}  // namespace

std::vector<ParameterSpec> Abc::parameters() {
    return {
        integer_parameter("population", 250, 2, 1e7,
                          "food sources (= employed bees = onlookers; colony of 2x this)"),
        integer_parameter("limit", 0, 0, 1e12,
                          "failed trials before a source is abandoned; 0: population x dimension"),
    };
}

Abc::Abc(Settings settings) : settings_(settings) {
    if (settings_.population < 2) throw Error("abc: population must be at least 2");
}

Abc::Settings::Settings() : Settings(default_parameters({"abc", "", Abc::parameters()})) {}

Abc::Settings::Settings(const ParameterSet& p)
    : population(std::size_t(p.integer("population"))), limit(std::size_t(p.integer("limit"))) {}

// One function of about 90 lines, on purpose: Karaboga's cycle (employed bees, onlookers, one
// scout) reads in the order the random numbers are drawn; the two bee phases share the lambdas
// `propose` and `select`, and the roulette lives in roulette_weights() above.
void Abc::optimize(Run& run) const {
    detail::require_coordinates(run, "abc");
    const auto D = Eigen::Index(run.dimension());
    const std::size_t N = settings_.population;
    const Bounds& box = run.bounds();
    Random& rng = run.random();
    const std::size_t limit = settings_.limit ? settings_.limit : N * std::size_t(D);

    Matrix X(D, Eigen::Index(N));
    run.initialize(X);
    std::vector<Fitness> f(N, Run::worst());
    run.evaluate(X, f);
    run.end_initialization();

    Matrix candidates(D, Eigen::Index(N));
    std::vector<Fitness> candidate_f(N);
    std::vector<std::size_t> source_of(N);  // which food source each candidate tries
    std::vector<std::size_t> trials(N, 0);
    std::vector<double> weight(N), cumulative(N);
    Matrix scout(D, 1);
    Fitness scout_f;

    // Candidate c: source s with one coordinate moved towards or away from a random partner.
    auto propose = [&](std::size_t c, std::size_t s) {
        const auto cc = Eigen::Index(c), ss = Eigen::Index(s);
        const auto partner = Eigen::Index(detail::other_index(rng, N, s));
        const auto j = Eigen::Index(rng.below(std::uint64_t(D)));
        const double phi = rng.uniform(-1.0, 1.0);
        candidates.col(cc) = X.col(ss);
        const double v = X(j, ss) + phi * (X(j, ss) - X(j, partner));
        candidates(j, cc) = std::clamp(v, box.lower[j], box.upper[j]);
        source_of[c] = s;
    };
    // Greedy selection of the first `evaluated` candidates, in bee order. A candidate no worse
    // than its source replaces it, but only a strict improvement resets the trial counter: on a
    // plateau (every source +inf under the death penalty) the sources still drift instead of
    // freezing.
    auto select = [&](std::size_t evaluated) {
        for (std::size_t c = 0; c < evaluated; ++c) {
            const std::size_t s = source_of[c];
            const bool improved = candidate_f[c] < f[s];
            if (improved || candidate_f[c] == f[s]) {
                f[s] = candidate_f[c];
                X.col(Eigen::Index(s)) = candidates.col(Eigen::Index(c));
            }
            trials[s] = improved ? 0 : trials[s] + 1;
        }
    };

    while (!run.should_stop()) {
        // Employed bees.
        for (std::size_t i = 0; i < N; ++i)
            propose(i, i);
        select(run.evaluate(candidates, candidate_f));

        // Onlookers: roulette over the sources' weights (uniform when all are 0).
        roulette_weights(f, weight);
        double total = 0.0;
        for (std::size_t i = 0; i < N; ++i) {
            total += weight[i];
            cumulative[i] = total;
        }
        const bool uniform = !(total > 0.0) || std::isinf(total);
        for (std::size_t c = 0; c < N; ++c) {
            std::size_t s;
            if (uniform) {
                s = std::size_t(rng.below(N));
            } else {
                const double r = rng.uniform() * total;
                s = std::size_t(std::upper_bound(cumulative.begin(), cumulative.end(), r) -
                                cumulative.begin());
                s = std::min(s, N - 1);
            }
            propose(c, s);
        }
        select(run.evaluate(candidates, candidate_f));

        // Scout: the most exhausted source, once at the limit, is replaced by a random one.
        const std::size_t tired =
            std::size_t(std::max_element(trials.begin(), trials.end()) - trials.begin());
        if (trials[tired] >= limit && run.remaining_evaluations() > 0) {
            run.initialize(scout);
            run.evaluate(scout, std::span<Fitness>(&scout_f, 1));
            X.col(Eigen::Index(tired)) = scout.col(0);
            f[tired] = scout_f;
            trials[tired] = 0;
        }
        run.end_iteration();
    }
}

}  // namespace starling::algorithms
