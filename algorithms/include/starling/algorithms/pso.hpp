#pragma once
// Particle swarm optimisation as the paper (section 3.1) and its public code run it: inertia w
// damped by a constant factor after every iteration, cognitive and social coefficients c1, c2,
// velocities limited to a fraction of each genotype range, and a particle that leaves its box is
// put back on the boundary with its velocity reversed. With the spherical-chain encoding this is
// SPSO; with phase-angle, theta-PSO. The encoding is the only difference.
//
// update = asynchronous (the default, the public code's loop): the global best is updated as
// soon as any particle improves on it, particle by particle. update = synchronous (the paper's
// algorithm 1): the whole swarm moves, is evaluated as one batch, then the global best moves.
// Solutions compare by the run's constraint rule (constraints.hpp).

#include "starling/core/optimizer.hpp"
#include "starling/core/parameters.hpp"

namespace starling::algorithms {

class Pso {
  public:
    // The defaults are written once, in parameters(): Settings() is parameters() at their
    // defaults, and Settings(p) reads each field from its parameter by name (pso.cpp).
    struct Settings {
        Settings();
        explicit Settings(const ParameterSet& parameters);
        std::size_t population;
        double inertia;  // w
        double inertia_damping;
        double c1;
        double c2;
        double velocity_fraction;
        bool asynchronous;  // update
    };

    explicit Pso(Settings settings) : settings_(settings) {}
    explicit Pso(const ParameterSet& parameters) : Pso(Settings(parameters)) {}

    std::string name() const { return "pso"; }
    const Settings& settings() const { return settings_; }
    void optimize(Run& run) const;

    static std::vector<ParameterSpec> parameters();

  private:
    Settings settings_;
};

}  // namespace starling::algorithms
