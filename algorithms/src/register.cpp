#include "starling/algorithms/register.hpp"

#include "starling/algorithms/abc.hpp"
#include "starling/algorithms/cmaes.hpp"
#include "starling/algorithms/de.hpp"
#include "starling/algorithms/ga.hpp"
#include "starling/algorithms/lshade.hpp"
#include "starling/algorithms/pso.hpp"
#include "starling/algorithms/qpso.hpp"
#include "starling/algorithms/spso_plus.hpp"

namespace starling::algorithms {

namespace {

// An optimizer built from its parameters alone, under a name that pairs it with a default
// encoding (one optimizer may have several names: pso, spso and theta-pso are one Pso).
template <class O>
void add_plain(Registry& registry, const std::string& name, const std::string& summary,
               const std::string& encoding, const std::string& reference,
               RunDefaults run_defaults = {}) {
    AlgorithmEntry entry{{name, summary, O::parameters()},
                         encoding,
                         reference,
                         [](const ParameterSet& p, const Registry&) { return AnyOptimizer(O(p)); }};
    entry.run_defaults = run_defaults;
    registry.add(std::move(entry));
}

// The paper's SPSO as its public code runs it: the death penalty (an infeasible path costs
// +inf) and random paths uniform in the spherical box. The other names default to Deb's rules
// and the problem's own start (for paths: near the straight line), which the paper leaves
// open and the competitors need to reach its values (docs/reproduction.md).
constexpr RunDefaults public_code_defaults{ConstraintRule::death, 1000.0, Initialization::uniform};

}  // namespace

void register_components(Registry& registry) {
    add_plain<Pso>(registry, "pso",
                   "particle swarm optimisation (inertia damping, velocity mirroring)", "cartesian",
                   "Kennedy & Eberhart 1995; Phung & Ha 2021, section 3.1");
    add_plain<Pso>(registry, "spso",
                   "spherical vector-based PSO: pso with the spherical-chain encoding",
                   "spherical-chain", "Phung & Ha 2021, section 4", public_code_defaults);
    add_plain<SpsoPlus>(registry, "spso-plus",
                        "SPSO against premature convergence: sub-swarms, time-varying inertia "
                        "and acceleration, a shrinking swarm, a final CMA-ES polish; restarts, "
                        "topologies, opposition, local search as switches",
                        "spherical-chain", "beyond Phung & Ha 2021: docs/algorithms.md",
                        public_code_defaults);
    add_plain<Pso>(registry, "theta-pso",
                   "phase angle-encoded PSO: pso with the phase-angle encoding", "phase-angle",
                   "Wei et al. 2008; Phung & Ha 2021, section 3.2");
    add_plain<Qpso>(registry, "qpso",
                    "quantum-behaved PSO (mean-best attractor, beta falling linearly)", "cartesian",
                    "Sun, Feng & Xu 2004; Sun et al. 2012; Phung & Ha 2021, section 3.3");
    registry.add(AlgorithmEntry{
        {"ga",
         "real-coded GA: tournament, SBX/blend, polynomial/gaussian mutation, elitism, plugin "
         "operators",
         Ga::parameters()},
        "cartesian",
        "Deb & Agrawal 1995 (SBX); Deb 2001 (polynomial mutation); Roberge et al. 2013 (path "
        "operators); Phung & Ha 2021, section 5.3",
        [](const ParameterSet& p, const Registry& r) { return AnyOptimizer(Ga(p, r)); }});
    add_plain<De>(registry, "de", "differential evolution DE/rand/1/bin", "cartesian",
                  "Storn & Price 1997; Phung & Ha 2021, section 5.3");
    add_plain<Abc>(
        registry, "abc", "artificial bee colony (employed, onlooker, scout phases)", "cartesian",
        "Karaboga & Basturk 2007, 2008; Karaboga & Akay 2009; Phung & Ha 2021, section 5.3");
    add_plain<Cmaes>(
        registry, "cmaes", "(mu/mu_w, lambda)-CMA-ES, bounds by reflection, optional IPOP restarts",
        "cartesian", "Hansen 2016 (tutorial, default parameters); Auger & Hansen 2005 (IPOP)");
    add_plain<Lshade>(registry, "lshade",
                      "L-SHADE: success-history DE with linear population size reduction",
                      "cartesian", "Tanabe & Fukunaga 2014");
}

}  // namespace starling::algorithms
