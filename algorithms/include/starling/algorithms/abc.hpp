#pragma once
// Artificial bee colony in Karaboga's standard form (Karaboga & Basturk 2007, 2008; Karaboga &
// Akay 2009). `population` food sources, one employed bee each and as many onlookers:
//   employed   each bee tries v = x_i with one coordinate j moved: v_j = x_ij + phi (x_ij - x_kj),
//              phi ~ U(-1, 1), k != i a random other source; v replaces x_i when it is no
//              worse, and anything but a strict improvement increments the trial counter
//              (the original keeps x_i on a tie, which freezes a colony whose sources are all
//              infeasible, +inf: here they drift until something feasible turns up);
//   onlookers  as many trials again, at sources chosen by roulette with probability
//              fit_i / sum fit, fit = 1 / (1 + f) for f >= 0 and 1 + |f| otherwise (an infinite
//              cost has fitness 0; when every source has fitness 0 the choice is uniform);
//   scout      the source with the most failed trials, if at least `limit`, is replaced by a
//   uniformly
//              random one (at most one scout per cycle, as in Karaboga's code).
// A moved coordinate outside the genotype box is clamped onto it.
//
// Batching, a documented departure from the sequential original: the original updates a source
// as soon as its bee has tried, so later bees of the same phase already see the change (as a
// partner, or as the source an onlooker tries). Here each phase draws all its candidates from the
// food sources as they were at the start of the phase and evaluates them as one batch (one
// virtual call), then applies the greedy selections in bee order (onlookers at the same source
// compete, in order, against the source as updated so far). Only that within-phase feedback is
// lost, which matters little with hundreds of sources.
//
// One cycle costs 2 x population evaluations (+1 for a scout). The default, 250 sources (a
// colony of 500 bees), spends 500 evaluations per cycle, like the paper's other algorithms with
// 500 individuals; the paper gives no ABC parameters. limit = 0 means population x dimension
// (Karaboga & Akay 2009).

#include "starling/core/optimizer.hpp"
#include "starling/core/parameters.hpp"

namespace starling::algorithms {

class Abc {
  public:
    // The defaults are written once, in parameters(): Settings() is parameters() at their
    // defaults, and Settings(p) reads each field from its parameter by name (abc.cpp).
    struct Settings {
        Settings();
        explicit Settings(const ParameterSet& parameters);
        std::size_t population;  // food sources = employed bees = onlookers
        std::size_t limit;       // trials before a source is abandoned; 0: population x D
    };

    explicit Abc(Settings settings);
    explicit Abc(const ParameterSet& parameters) : Abc(Settings(parameters)) {}

    std::string name() const { return "abc"; }
    const Settings& settings() const { return settings_; }
    void optimize(Run& run) const;

    static std::vector<ParameterSpec> parameters();

  private:
    Settings settings_;
};

}  // namespace starling::algorithms
