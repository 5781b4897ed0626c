#pragma once
// Quantum-behaved particle swarm optimisation (Sun, Feng & Xu 2004; Sun et al. 2012), as the
// paper's section 3.3 states it. Particles have no velocity; each coordinate is sampled around a
// local attractor
//   p = a l_i + (1 - a) l_g,                    a ~ U(0, 1)
//   x = p +/- beta |mbest - x| ln(1/u),          u ~ U(0, 1], sign + or - with probability 1/2
// where l_i is the particle's best position, l_g the swarm's, and mbest the mean of all personal
// bests (the paper writes L = 2 beta |mbest - x| and x = p +/- 0.5 L ln(1/u), the same thing).
// The contraction-expansion coefficient beta falls linearly from beta_start to beta_end over the
// run (Sun et al.'s recommended 1.0 -> 0.5); the run's length is read from its termination (see
// detail/run_length.hpp; with only a time or target limit, 10000 x dimension evaluations).
// A coordinate sampled outside the genotype box is clamped onto its boundary. The swarm moves
// synchronously: all particles are sampled, evaluated as one batch, then the bests are updated.

#include "starling/core/optimizer.hpp"
#include "starling/core/parameters.hpp"

namespace starling::algorithms {

class Qpso {
  public:
    // The defaults are written once, in parameters(): Settings() is parameters() at their
    // defaults, and Settings(p) reads each field from its parameter by name (qpso.cpp).
    struct Settings {
        Settings();
        explicit Settings(const ParameterSet& parameters);
        std::size_t population;
        double beta_start;
        double beta_end;
    };

    explicit Qpso(Settings settings);
    explicit Qpso(const ParameterSet& parameters) : Qpso(Settings(parameters)) {}

    std::string name() const { return "qpso"; }
    const Settings& settings() const { return settings_; }
    void optimize(Run& run) const;

    static std::vector<ParameterSpec> parameters();

  private:
    Settings settings_;
};

}  // namespace starling::algorithms
