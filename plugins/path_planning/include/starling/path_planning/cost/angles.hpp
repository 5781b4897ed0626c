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

// Is the angle between two plane vectors above a threshold? Both cost modes count a turn or a
// change of climb only above one (45 degrees in the public code), and most angles are clearly
// under it: those need no arc tangent.
enum class AngleVerdict : unsigned char { below, above, close_call };

class AngleThreshold {
  public:
    // A threshold in degrees; outside (0, 180) every angle is a close call (left to the arc
    // tangent, as the cost terms define their angles).
    explicit AngleThreshold(double degrees) {
        if (!(degrees > 0.0 && degrees < 180.0)) return;
        const double radians = degrees / degrees_per_radian;
        cos_ = vector_math::cos(radians);
        sin_ = vector_math::sin(radians);
    }

    // The angle between vectors a and b, given as cross = |a x b| >= 0 and dot = a . b. With
    // (cross, dot) = |a||b| (sin phi, cos phi), phi in [0, pi], and the threshold T in (0, pi):
    // phi > T exactly when sin(phi - T) = (cross cos T - dot sin T) / (|a||b|) > 0. Decided only
    // with a margin of 1e-10 of |cross| + |dot| >= |a||b|, a million times the rounding of
    // either way of deciding (a few ulps of |a||b| here, an ulp of the arc tangent there); the
    // rest are close calls, for the arc tangent to decide.
    AngleVerdict compare(double cross, double dot) const {
        if (cos_ == 0.0 && sin_ == 0.0) return AngleVerdict::close_call;
        const double gap = cross * cos_ - dot * sin_;
        if (std::abs(gap) > 1e-10 * (cross + std::abs(dot)))
            return gap > 0.0 ? AngleVerdict::above : AngleVerdict::below;
        return AngleVerdict::close_call;
    }

  private:
    double cos_ = 0.0, sin_ = 0.0;
};

// The (length, rise) direction of a segment for its climb angle atan2(rise, length): a
// segment with neither reads as the direction (1, 0), as atan2(0, 0) = 0 does.
inline double climb_length(double length, double rise) {
    return (length == 0.0 && rise == 0.0) ? 1.0 : length;
}

// The change of climb angle between two consecutive segments against a threshold: the angle
// between their (length, rise) directions.
inline AngleVerdict compare_climbs(const AngleThreshold& threshold, double length1, double rise1,
                                   double length2, double rise2) {
    const double u = climb_length(length1, rise1), w = climb_length(length2, rise2);
    return threshold.compare(std::abs(u * rise2 - rise1 * w), u * w + rise1 * rise2);
}

}  // namespace starling::path_planning
