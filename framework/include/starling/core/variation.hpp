#pragma once
// Problem-specific variation operators: an extension point for optimizers that mutate or
// recombine (the GA). A plugin registers operators by name; an optimizer that takes a list of
// operator names asks the registry for them. An operator works on a genotype in place and must
// leave it inside the genotype box.

#include "starling/core/random.hpp"
#include "starling/core/types.hpp"

#include <optional>
#include <span>
#include <string>

namespace starling {

// What an operator may look at besides the genotype.
struct VariationContext {
    const Bounds& genotype_bounds;
    const std::optional<ChainAnchor>& anchor;  // the problem's, if it has one
    const std::string& encoding;               // the encoding's name (operators may require one)
};

class VariationOperator {
  public:
    virtual ~VariationOperator() = default;
    virtual std::string name() const = 0;
    // Changes `genotype` in place; the result must lie inside context.genotype_bounds.
    virtual void apply(std::span<double> genotype, const VariationContext& context,
                       Random& random) const = 0;
};

}  // namespace starling
