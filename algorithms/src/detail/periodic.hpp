#pragma once
// Coordinates on a circle (an encoding's periodic_coordinates(): an angle whose genotype range
// is exactly one turn), for the optimizers that wrap them round instead of clamping them (pso,
// spso-plus). Internal to algorithms/.

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

namespace starling::algorithms::detail {

// The shortest signed way from one angle to another on a circle of circumference `period`.
inline double around(double delta, double period) {
    return delta - period * std::round(delta / period);
}

// x brought back into [lower, lower + period] by whole periods (clamped too: rounding in the
// subtraction can land a last bit outside).
inline double wrapped(double x, double lower, double period) {
    return std::clamp(x - period * std::floor((x - lower) / period), lower, lower + period);
}

// One flag per genotype coordinate: 1 where the encoding declares it periodic.
inline std::vector<char> periodic_flags(std::size_t dimension,
                                        std::span<const std::size_t> periodic) {
    std::vector<char> flags(dimension, 0);
    for (const std::size_t d : periodic)
        if (d < dimension) flags[d] = 1;
    return flags;
}

}  // namespace starling::algorithms::detail
