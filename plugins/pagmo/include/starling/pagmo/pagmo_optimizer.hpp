#pragma once
// PagmoOptimizer: one of pagmo's algorithms as a starling optimizer (pagmo-de, pagmo-cmaes, ...).
//
// optimize(run) builds a pagmo population in run.bounds() and evolves it, every evaluation going
// through the Run (exact budget, best-so-far, convergence trace). Its seeds (population and
// algorithm) are drawn from run.random(), so a run is a function of its seed. How each algorithm
// is stepped (per generation, or one schedule for the whole run), how pagmo's tolerance exits are
// kept from stalling a run whose costs are all infinite or all equal, and the restarts of
// pagmo-cmaes/pagmo-xnes are described in docs/pagmo.md.
//
//   AnyOptimizer o = PagmoOptimizer("pagmo-de", default_parameters(info));
//
// Deliberately free of pagmo headers: the bridge's own sources are the only code compiled
// against them (see isa_guard.hpp).

#include "starling/core/optimizer.hpp"
#include "starling/core/parameters.hpp"
#include "starling/core/registry.hpp"

#include <string>
#include <vector>

namespace starling::pagmo_bridge {

namespace detail {
struct AlgorithmRecipe;
}

class PagmoOptimizer {
  public:
    // Throws starling::Error for a name that is not bridged, starling::ConfigError for
    // parameters pagmo would reject.
    PagmoOptimizer(const std::string& name, const ParameterSet& parameters);

    std::string name() const;
    void optimize(Run& run) const;

  private:
    const detail::AlgorithmRecipe* recipe_;
    ParameterSet parameters_;
};

// The registry entries of every bridged algorithm (what register_components adds).
std::vector<AlgorithmEntry> pagmo_algorithm_entries();
// Their names, in catalogue order.
std::vector<std::string> pagmo_algorithm_names();

}  // namespace starling::pagmo_bridge
