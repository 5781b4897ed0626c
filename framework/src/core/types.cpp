#include "starling/core/types.hpp"

#include "starling/core/error.hpp"

#include <algorithm>

namespace starling {

Bounds::Bounds(Vector lo, Vector hi) : lower(std::move(lo)), upper(std::move(hi)) {
    if (lower.size() != upper.size()) throw Error("bounds: lower and upper have different sizes");
    for (Eigen::Index i = 0; i < lower.size(); ++i)
        if (!(lower[i] <= upper[i]))
            throw Error("bounds: lower > upper at index " + std::to_string(i));
}

Bounds Bounds::uniform(std::size_t dimension, double lo, double hi) {
    return Bounds(Vector::Constant(Eigen::Index(dimension), lo),
                  Vector::Constant(Eigen::Index(dimension), hi));
}

bool Bounds::contains(std::span<const double> x) const {
    if (x.size() != size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (!(x[i] >= lower[Eigen::Index(i)] && x[i] <= upper[Eigen::Index(i)])) return false;
    return true;
}

void Bounds::clamp(std::span<double> x) const {
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = std::clamp(x[i], lower[Eigen::Index(i)], upper[Eigen::Index(i)]);
}

}  // namespace starling
