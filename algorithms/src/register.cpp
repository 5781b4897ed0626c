#include "starling/algorithms/register.hpp"

#include "starling/algorithms/pso.hpp"

namespace starling::algorithms {

namespace {

// One optimizer, several names: each name pairs it with a default encoding.
void add_pso(Registry& registry, const std::string& name, const std::string& summary,
             const std::string& encoding, const std::string& reference) {
    registry.add(AlgorithmEntry{{name, summary, Pso::parameters()},
                                encoding,
                                reference,
                                [](const ParameterSet& p, const Registry&) { return AnyOptimizer(Pso(p)); }});
}

}  // namespace

void register_components(Registry& registry) {
    add_pso(registry, "pso", "particle swarm optimisation (inertia damping, velocity mirroring)",
            "cartesian", "Kennedy & Eberhart 1995; Phung & Ha 2021, section 3.1");
    add_pso(registry, "spso", "spherical vector-based PSO: pso with the spherical-chain encoding",
            "spherical-chain", "Phung & Ha 2021, section 4");
    add_pso(registry, "theta-pso", "phase angle-encoded PSO: pso with the phase-angle encoding",
            "phase-angle", "Wei et al. 2008; Phung & Ha 2021, section 3.2");
}

}  // namespace starling::algorithms
