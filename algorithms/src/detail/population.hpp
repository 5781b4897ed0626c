#pragma once
// Small pieces every population-based optimizer in algorithms/ needs: a uniform initial
// population, the index of the best fitness and a ranking by fitness. Internal to algorithms/.

#include "starling/core/error.hpp"
#include "starling/core/random.hpp"
#include "starling/core/run.hpp"

#include <algorithm>
#include <numeric>
#include <span>
#include <vector>

namespace starling::algorithms::detail {

// Index arithmetic needs at least one coordinate; say so instead of dividing by zero.
inline void require_coordinates(const Run& run, const std::string& algorithm) {
    if (run.dimension() == 0)
        throw Error(algorithm + ": the genotype has no coordinates (problem '" +
                    run.problem().name() + "' through encoding '" + run.encoding().name() + "')");
}

// Fills every column of X uniformly inside the box. Columns outer, coordinates inner: the order
// the random numbers are drawn in is part of a run's reproducibility.
inline void fill_uniform(MatrixOut X, const Bounds& box, Random& rng) {
    for (Eigen::Index i = 0; i < X.cols(); ++i)
        for (Eigen::Index d = 0; d < X.rows(); ++d)
            X(d, i) = rng.uniform(box.lower[d], box.upper[d]);
}

// The first index of the best value (0 for an empty span). Fitness compares by the run's
// constraint rule and is never NaN, so the comparison is a strict weak order.
template <class F>
Eigen::Index best_index(std::span<const F> f) {
    return Eigen::Index(std::min_element(f.begin(), f.end()) - f.begin());
}
inline Eigen::Index best_index(const std::vector<Fitness>& f) {
    return best_index(std::span<const Fitness>(f));
}

// Sorts `order` (resized to f.size()) so that f[order[0]] <= f[order[1]] <= ...; ties keep index
// order, so a population of equal (e.g. all infinite) values ranks deterministically.
inline void rank_by_fitness(std::span<const Fitness> f, std::vector<std::size_t>& order) {
    order.resize(f.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return f[a] < f[b]; });
}

// The same ranking with ties broken at random instead of by index. For algorithms whose
// individuals keep their index from one generation to the next (L-SHADE), index order would
// favour the same few individuals on a plateau (an all-infeasible population).
inline void rank_by_fitness(std::span<const Fitness> f, std::vector<std::size_t>& order,
                            Random& rng) {
    order.resize(f.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    for (std::size_t i = order.size(); i > 1; --i)
        std::swap(order[i - 1], order[std::size_t(rng.below(i))]);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return f[a] < f[b]; });
}

// A uniform index in [0, n) different from `excluded` (n >= 2).
inline std::size_t other_index(Random& rng, std::size_t n, std::size_t excluded) {
    std::size_t k = std::size_t(rng.below(n - 1));
    return k >= excluded ? k + 1 : k;
}

}  // namespace starling::algorithms::detail
