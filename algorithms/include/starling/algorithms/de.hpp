#pragma once
// Differential evolution, DE/rand/1/bin (Storn & Price 1997). For each target x_i a mutant
//   v = x_r1 + F (x_r2 - x_r3)            r1, r2, r3, i all different
// is crossed with x_i binomially (each coordinate from v with probability CR, one coordinate,
// chosen at random, always from v), and the trial replaces x_i when it is no worse. The whole
// trial population is evaluated as one batch, then selection runs (a generational DE, as in the
// original). A trial coordinate outside the genotype box is put halfway between the target's
// coordinate and the violated bound (the repair of JADE/SHADE), so the box is never left and the
// information in the direction of the move is kept.
//
// The paper (section 5.3) runs DE with 100 individuals for 1000 iterations so that it spends as
// many evaluations as the PSO variants (500 x 200); F and CR are not given there and default to
// 0.5 and 0.9, Storn & Price's usual starting point.

#include "starling/core/optimizer.hpp"
#include "starling/core/parameters.hpp"

namespace starling::algorithms {

class De {
  public:
    // The defaults are written once, in parameters(): Settings() is parameters() at their
    // defaults, and Settings(p) reads each field from its parameter by name (de.cpp).
    struct Settings {
        Settings();
        explicit Settings(const ParameterSet& parameters);
        std::size_t population;
        double differential_weight;  // F
        double crossover_rate;       // CR
    };

    explicit De(Settings settings);
    explicit De(const ParameterSet& parameters) : De(Settings(parameters)) {}

    std::string name() const { return "de"; }
    const Settings& settings() const { return settings_; }
    void optimize(Run& run) const;

    static std::vector<ParameterSpec> parameters();

  private:
    Settings settings_;
};

}  // namespace starling::algorithms
