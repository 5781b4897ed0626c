#include "starling/path_planning/cost/paper_terms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace starling::path_planning {

namespace {
constexpr double infinity = std::numeric_limits<double>::infinity();
}

AltitudeTerm::AltitudeTerm(const PathModel& m)
    : terrain_(m.terrain),
      middle_((m.altitude_max + m.altitude_min) / 2.0),
      lowest_(std::max(m.altitude_min, m.ground_clearance)),
      highest_(m.altitude_max),
      clearance_(m.ground_clearance),
      sample_step_(std::min(m.terrain->spacing_x(), m.terrain->spacing_y())) {}

double AltitudeTerm::out_of_band(const PathGeometry& path) const {
    double outside = 0.0;  // metres outside [max(h_min, clearance), h_max], summed
    for (std::size_t k = 1; k + 1 < path.points(); ++k) {
        const double h = path.agl[k];
        outside += h < lowest_ ? lowest_ - h : (h > highest_ ? h - highest_ : 0.0);
    }
    return outside;
}

bool AltitudeTerm::screen(const PathGeometry& path) const {
    // The height band needs no ground: a path outside it ends before the DEM is read.
    return out_of_band(path) == 0.0;
}

bool AltitudeTerm::samples_clear_ground(const PathGeometry& path, std::size_t s, std::size_t level,
                                        std::size_t first, std::size_t last, double samples) const {
    const double ax = path.x[s], ay = path.y[s], az = path.z[s];
    const double sx = path.dx[s], sy = path.dy[s];
    const double dz = path.z[s + 1] - az;
    const std::size_t run = Terrain::block_pixels(level);
    for (std::size_t begin = first; begin <= last; begin += run) {
        const std::size_t end = std::min(begin + run - 1, last);
        const double t0 = double(begin) / samples, t1 = double(end) / samples;
        const double lowest = std::min(az + t0 * dz, az + t1 * dz);
        const float highest =
            terrain_->block_maximum(level, ax + t0 * sx, ay + t0 * sy, ax + t1 * sx, ay + t1 * sy);
        if (lowest - clearance_ >= double(highest) + 1e-6) continue;  // clearly high enough
        if (level > 0) {
            if (!samples_clear_ground(path, s, level - 1, begin, end, samples)) return false;
            continue;
        }
        for (std::size_t k = begin; k <= end; ++k) {
            const double t = double(k) / samples;
            const double ground = terrain_->height_at(ax + t * sx, ay + t * sy);
            if (az + t * dz - ground < clearance_) return false;
        }
    }
    return true;
}

bool AltitudeTerm::segment_clears_ground(const PathGeometry& path, std::size_t s) const {
    // Samples every sample_step_ or less, at t = k / samples (the end points are checked with
    // the waypoints). Runs of b samples span at most one block of b x b pixels in each
    // direction, so a run whose lowest altitude clears the highest pixel of the blocks it
    // touches needs no sampling: the answer is the same as sampling it, only sooner.
    const double samples = std::ceil(path.horizontal[s] / sample_step_);
    if (samples < 2.0) return true;
    // Most segments fly clearly above everything under them: one test of the whole segment
    // against the coarsest blocks its samples touch settles them (any run of samples may be
    // tested that way: it lies in the bounding box of its ends). The others are tested in runs.
    const auto last = std::size_t(samples) - 1;
    const std::size_t top = Terrain::block_levels - 1;
    if (last > Terrain::block_pixels(top)) {
        const double t0 = 1.0 / samples, t1 = double(last) / samples;
        const double az = path.z[s], dz = path.z[s + 1] - az;
        const double lowest = std::min(az + t0 * dz, az + t1 * dz);
        const double ax = path.x[s], ay = path.y[s];
        const float highest =
            terrain_->block_maximum(top, ax + t0 * path.dx[s], ay + t0 * path.dy[s],
                                    ax + t1 * path.dx[s], ay + t1 * path.dy[s]);
        if (lowest - clearance_ >= double(highest) + 1e-6) return true;
    }
    return samples_clear_ground(path, s, top, 1, last, samples);
}

double AltitudeTerm::ground_shortfall(const PathGeometry& path, std::size_t s) const {
    const double samples = std::ceil(path.horizontal[s] / sample_step_);
    double worst = 0.0;
    for (double k = 1.0; k < samples; k += 1.0) {
        const double t = k / samples;
        const double ground =
            terrain_->height_at(path.x[s] + t * path.dx[s], path.y[s] + t * path.dy[s]);
        const double agl = path.z[s] + t * (path.z[s + 1] - path.z[s]) - ground;
        worst = std::max(worst, clearance_ - agl);
    }
    return worst;
}

TermValue AltitudeTerm::evaluate(const PathGeometry& path, bool stop_early,
                                 double& violation) const {
    // Eq. 3: inside the band costs the distance to its middle; outside is infeasible.
    double cost = 0.0;
    for (std::size_t k = 1; k + 1 < path.points(); ++k)
        cost += std::abs(path.agl[k] - middle_);
    const double outside = out_of_band(path);
    if (stop_early && outside > 0.0) return {infinity, cost};
    double below_clearance = 0.0;
    for (std::size_t s = 0; s < path.segments(); ++s) {
        if (segment_clears_ground(path, s)) continue;
        if (stop_early) return {infinity, cost};
        below_clearance += ground_shortfall(path, s);
    }
    violation += outside;
    violation += below_clearance;
    return {outside > 0.0 || below_clearance > 0.0 ? infinity : cost, cost};
}

}  // namespace starling::path_planning
