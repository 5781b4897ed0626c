#pragma once
// Angles in degrees as both cost modes compute them.

#include <cmath>
#include <numbers>

namespace starling::path_planning {

// Octave's atan2d(y, x) is 180 ./ pi .* atan2(y, x): the factor is rounded first.
inline constexpr double degrees_per_radian = 180.0 / std::numbers::pi;

inline double atan2d(double y, double x) {
    return degrees_per_radian * std::atan2(y, x);
}

}  // namespace starling::path_planning
