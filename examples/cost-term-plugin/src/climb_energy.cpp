// A cost term that starling does not have, as an out-of-tree plugin: the energy spent climbing.
// A multirotor's energy per metre of climb is m g / efficiency, far more than per metre flown
// level, so a path that goes up and down over every ridge costs more than its length says.
//
//   value     metres climbed along the path, summed over segments (absolute altitudes), minus
//             `recovery` times the metres descended (energy won back; 0 by default), never < 0
//   max_climb when > 0, a budget: climbing more is infeasible (+inf), and the violation is the
//             excess in metres, so the constraint rules can steer a swarm back under it
//
// A scenario in safe mode asks for it by name and weighs it like any other term:
//   cost: {terms: [{name: climb-energy, max_climb: 400}], weights: {climb-energy: 2}}

#include "starling/core/registry.hpp"
#include "starling/path_planning/cost/path_cost_term.hpp"

#include <algorithm>
#include <limits>
#include <memory>

namespace climb_energy {

using namespace starling;
using namespace starling::path_planning;

class ClimbEnergyTerm final : public CopyablePathCostTerm<ClimbEnergyTerm> {
  public:
    ClimbEnergyTerm(double recovery, double max_climb)
        : recovery_(recovery), max_climb_(max_climb) {}

    bool hard() const override { return max_climb_ > 0.0; }

    TermValue evaluate(const PathGeometry& path, bool, double& violation) const override {
        double climbed = 0.0, descended = 0.0;
        for (std::size_t s = 0; s < path.segments(); ++s) {
            const double rise = path.z[s + 1] - path.z[s];
            (rise > 0.0 ? climbed : descended) += std::abs(rise);
        }
        const double energy = std::max(climbed - recovery_ * descended, 0.0);
        if (max_climb_ > 0.0 && climbed > max_climb_) {
            violation += climbed - max_climb_;
            return {std::numeric_limits<double>::infinity(), energy};
        }
        return {energy, energy};
    }

  private:
    double recovery_;
    double max_climb_;
};

void register_components(Registry& registry) {
    add_cost_term(
        registry,
        {{"climb-energy",
          "metres climbed along the path, less the share of descent won back (plugin example)",
          {real_parameter("recovery", 0.0, 0.0, 1.0,
                          "fraction of each metre descended that is won back"),
           real_parameter("max_climb", 0.0, 0.0, {},
                          "metres of climb allowed in all (0: no limit); more is infeasible")}},
         "",   // results name it by its name, climb-energy
         1.0,  // its weight unless the scenario gives one
         [](const CostTermContext& c) {
             return std::make_unique<ClimbEnergyTerm>(c.parameters.real("recovery"),
                                                      c.parameters.real("max_climb"));
         }});
}

}  // namespace climb_energy
