#pragma once
// cartesian: the genotype is the decision vector itself (the identity).

#include "starling/core/encoding.hpp"

namespace starling::encodings {

class Cartesian {
  public:
    explicit Cartesian(const EncodingContext& context);

    std::string name() const { return "cartesian"; }
    const Bounds& genotype_bounds() const { return bounds_; }
    std::size_t decision_dimension() const { return bounds_.size(); }
    std::string repair_rule() const {
        return "none needed: the genotype box is the problem's box and optimizers keep genotypes "
               "inside it";
    }
    void decode(std::span<const double> g, std::span<double> x) const;
    void encode(std::span<const double> x, std::span<double> g) const;

  private:
    Bounds bounds_;
};

}  // namespace starling::encodings
