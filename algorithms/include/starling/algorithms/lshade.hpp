#pragma once
// L-SHADE (Tanabe & Fukunaga 2014, the CEC 2014 winner): differential evolution with
//   current-to-pbest/1/bin   v = x_i + F (x_pbest - x_i) + F (x_r1 - x~_r2), x_pbest one of the
//                            best max(2, round(p N)) individuals, x~_r2 from the population or
//                            the archive of recently replaced parents (size archive_rate x N);
//   success-history memory   H pairs (M_CR, M_F), initially 0.5; each individual draws a cell,
//                            CR ~ N(M_CR, 0.1) clipped to [0, 1] (0 once the cell is terminal),
//                            F ~ Cauchy(M_F, 0.1) redrawn while <= 0, cut at 1; after each
//                            generation one cell (in turn) becomes the improvement-weighted
//                            Lehmer mean of the successful CR and F values;
//   linear population size reduction   N shrinks from initial_population to min_population as
//                            the run's length is used up, dropping the worst individuals.
// A mutant coordinate outside the genotype box is set halfway between the parent's coordinate
// and the violated bound, as in the authors' code. Trials are evaluated as one batch per
// generation.
//
// The run's length (for the size reduction) is the evaluation budget when the termination has
// one, as in the paper; with an iteration limit T instead, generation g is the fraction g / T of
// the run (the larger of the two when both are set); with only a time or target limit, a budget
// of 10000 x dimension evaluations (the CEC convention) is assumed. See detail/run_length.hpp.
//
// Infinite costs: an improvement over an infinite parent has infinite weight; when a generation
// has such improvements, only they share the memory update, equally (no inf / inf). A trial
// replaces its parent when it is no worse, as in the authors' code, except that an infinite
// trial never replaces an infinite parent: otherwise an all-infeasible population (every random
// path of the paper's scenarios) accepts every trial and current-to-pbest contracts it to a
// point before anything feasible is found (on christmas-ref, cartesian, 100500 evaluations: 2
// or 3 feasible runs of 5 before, 10 of 10 after). Ties in the
// ranking (p-best choice, size reduction) are broken at random, so an all-infeasible population
// is not pulled towards its lowest indices.

#include "starling/core/optimizer.hpp"
#include "starling/core/parameters.hpp"

namespace starling::algorithms {

class Lshade {
  public:
    // The defaults are written once, in parameters(): Settings() is parameters() at their
    // defaults, and Settings(p) reads each field from its parameter by name (lshade.cpp).
    struct Settings {
        Settings();
        explicit Settings(const ParameterSet& parameters);
        std::size_t initial_population;  // 0: 18 x dimension
        std::size_t min_population;
        std::size_t memory_size;  // H
        double archive_rate;
        double p_best;
    };

    explicit Lshade(Settings settings);
    explicit Lshade(const ParameterSet& parameters) : Lshade(Settings(parameters)) {}

    std::string name() const { return "lshade"; }
    const Settings& settings() const { return settings_; }
    void optimize(Run& run) const;

    static std::vector<ParameterSpec> parameters();

  private:
    Settings settings_;
};

}  // namespace starling::algorithms
