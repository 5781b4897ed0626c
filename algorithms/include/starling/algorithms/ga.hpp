#pragma once
// A real-coded generational genetic algorithm with elitism:
//   selection   tournament of `tournament` individuals drawn with replacement;
//   crossover   with probability crossover_rate per pair of parents, either simulated binary
//               crossover (SBX, Deb & Agrawal 1995, in its bounded form: each coordinate is
//               crossed with probability 1/2 and the spread respects the box) or blend
//               crossover BLX-alpha (Eshelman & Schaffer 1993);
//   mutation    each coordinate with probability mutated_genes / dimension, either polynomial
//               (Deb's bounded form) or gaussian (sigma a fraction of the coordinate's range);
//   operators   problem-specific variation operators registered by plugins (variation.hpp),
//               named in `operators`: after crossover and mutation, each child is changed by
//               one of them, picked uniformly, with probability operator_rate;
//   elitism     the `elites` best individuals pass to the next generation unchanged and are
//               not evaluated again.
// Every child is clamped into the genotype box before it is evaluated, as one batch per
// generation.
//
// The paper's GA (section 5.3) follows Roberge et al. 2013, whose mutations are three path
// operators: add a node, delete a node, merge two nodes. The path plugin registers them as
// path-add-node, path-delete-node and path-merge-nodes; `operators: path-add-node,
// path-delete-node, path-merge-nodes` uses them. Operators are built with their default
// parameters and must be stateless (one GA object serves runs on several threads).

#include "starling/core/optimizer.hpp"
#include "starling/core/parameters.hpp"
#include "starling/core/variation.hpp"

#include <memory>
#include <vector>

namespace starling {
class Registry;
}

namespace starling::algorithms {

class Ga {
  public:
    enum class Crossover { sbx, blend };
    enum class Mutation { polynomial, gaussian };

    // The defaults are written once, in parameters(): Settings() is parameters() at their
    // defaults, and Settings(p) reads each field from its parameter by name (ga.cpp).
    // The operators are objects, not a parameter: Settings(p) leaves them empty, and
    // Ga(p, registry) builds the ones p.text("operators") names.
    struct Settings {
        Settings();
        explicit Settings(const ParameterSet& parameters);
        std::size_t population;
        std::size_t tournament;
        std::size_t elites;
        Crossover crossover;
        double crossover_rate;
        double sbx_eta;
        double blend_alpha;
        Mutation mutation;
        double mutated_genes;  // expected mutated coordinates per child
        double polynomial_eta;
        double gaussian_sigma;  // fraction of each coordinate's range
        std::vector<std::shared_ptr<const VariationOperator>> operators;
        double operator_rate;
    };

    explicit Ga(Settings settings);
    // Looks the names in parameters.text("operators") up in the registry; an unknown name
    // throws starling::Error listing the registered operators.
    Ga(const ParameterSet& parameters, const Registry& registry);

    std::string name() const { return "ga"; }
    const Settings& settings() const { return settings_; }
    void optimize(Run& run) const;

    static std::vector<ParameterSpec> parameters();

  private:
    Settings settings_;
};

}  // namespace starling::algorithms
