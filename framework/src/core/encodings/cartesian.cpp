#include "starling/core/encodings/cartesian.hpp"

#include <algorithm>

namespace starling::encodings {

Cartesian::Cartesian(const EncodingContext& context) : bounds_(context.decision_bounds) {}

void Cartesian::decode(std::span<const double> g, std::span<double> x) const {
    std::copy(g.begin(), g.end(), x.begin());
}

void Cartesian::encode(std::span<const double> x, std::span<double> g) const {
    std::copy(x.begin(), x.end(), g.begin());
    bounds_.clamp(g);
}

}  // namespace starling::encodings
