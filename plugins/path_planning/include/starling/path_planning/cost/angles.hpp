#pragma once
// Angles in degrees as both cost modes compute them.

#include "starling/core/vector_math.hpp"

#include <cmath>
#include <numbers>

namespace starling::path_planning {

// Octave's atan2d(y, x) is 180 ./ pi .* atan2(y, x): the factor is rounded first.
inline constexpr double degrees_per_radian = 180.0 / std::numbers::pi;

// SLEEF's arc tangent, not glibc's: glibc picks a variant by processor (with or without fused
// multiply-adds) and the variants differ in the last bit; this one is the same everywhere.
inline double atan2d(double y, double x) {
    return degrees_per_radian * vector_math::atan2(y, x);
}

}  // namespace starling::path_planning
