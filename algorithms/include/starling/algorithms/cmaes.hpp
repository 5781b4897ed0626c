#pragma once
// (mu/mu_w, lambda)-CMA-ES with the default strategy parameters of Hansen's tutorial ("The CMA
// Evolution Strategy: A Tutorial", 2016, table 1): lambda = 4 + floor(3 ln n), mu = lambda / 2,
// positive log-linear recombination weights, cumulative step-size adaptation (c_sigma, d_sigma),
// rank-one and rank-mu covariance updates (c_c, c_1, c_mu) with the h_sigma stall, and the
// eigendecomposition (Eigen's SelfAdjointEigenSolver) refreshed every
// max(1, floor(1 / (10 n (c_1 + c_mu)))) generations.
//
// Coordinates. The search runs in the genotype box scaled to the unit cube, so sigma0 is a
// fraction of every coordinate's range (default 0.3, the tutorial's advice for a box) and one
// isotropic start suits boxes of any shape. The initial mean is uniform in the box (or its
// centre, initial_mean = centre).
//
// Bounds. The distribution itself is unconstrained; every sample is folded into the box by
// reflection at its faces (a triangle wave of period 2 in unit coordinates, so any distance
// folds back in) and the folded point is what is evaluated, while the unfolded sample drives the
// update. This is the idea of pycma's BoundTransform, piecewise linear instead of its quadratic
// ends: nothing outside the box is ever evaluated, no penalty scale needs tuning, and an optimum
// on a face stays reachable (it becomes the fold point). sigma is capped at 2 unit-cube widths,
// where the folded samples are already close to uniform in the box.
//
// Infinite costs (infeasible samples), two departures from the unconstrained algorithm:
//  - recombination and the rank-mu update use only the selected samples with finite values,
//    their weights renormalised (and mu_eff recomputed for the paths): an infinite sample's
//    rank is arbitrary and carries no information;
//  - a generation with no finite value changes nothing but sigma: before this distribution has
//    seen a finite value, sigma grows by exp(0.2 + c_sigma / d_sigma) (Hansen's flat-fitness
//    rule) until the samples cover the box; after, the samples overshot the feasible region
//    and sigma shrinks by the same factor (TolX then ends a distribution lost outside it).
// On christmas-ref (cartesian, 100500 evaluations, 5 seeds) these took the median final cost
// from about 20000 (a random search once sigma had grown) to 6650, 5730 with IPOP.
// Flat finite fitness (the best and the ceil(0.7 lambda)-th value equal) grows sigma by the same
// factor, as in cmaes.m.
//
// Stopping and restarts. A run of the distribution ends on TolX (sigma times every coordinate's
// spread and the evolution path below tolerance_x), TolFun (the best values of the last
// 10 + ceil(30 n / lambda) generations and the current ones within tolerance_fun, finite values
// only), ConditionCov (condition number of C above 1e14), NoEffectAxis and NoEffectCoord
// (Hansen's definitions), or a failed decomposition. With restarts = none the optimizer then
// tells the run it has stopped (stop reason "optimizer"); with restarts = ipop (Auger & Hansen
// 2005) it starts again from a new random mean with lambda multiplied by population_growth, up to
// max_restarts times.

#include "starling/core/optimizer.hpp"
#include "starling/core/parameters.hpp"

namespace starling::algorithms {

class Cmaes {
  public:
    // The defaults are written once, in parameters(): Settings() is parameters() at their
    // defaults, and Settings(p) reads each field from its parameter by name (cmaes.cpp).
    struct Settings {
        Settings();
        explicit Settings(const ParameterSet& parameters);
        std::size_t population;  // lambda; 0: 4 + floor(3 ln n)
        double sigma0;           // initial step, a fraction of each coordinate's range
        bool random_start;       // initial_mean = random: uniform in the box, else its centre
        bool ipop;               // restarts = ipop: restart with a larger population
        std::size_t max_restarts;
        double population_growth;
        double tolerance_x;    // in unit-cube coordinates
        double tolerance_fun;  // in fitness units
    };

    explicit Cmaes(Settings settings);
    explicit Cmaes(const ParameterSet& parameters) : Cmaes(Settings(parameters)) {}

    std::string name() const { return "cmaes"; }
    const Settings& settings() const { return settings_; }
    void optimize(Run& run) const;

    static std::vector<ParameterSpec> parameters();

  private:
    Settings settings_;
};

}  // namespace starling::algorithms
