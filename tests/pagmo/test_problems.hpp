#pragma once
// Small problems and an encoding for the pagmo bridge's tests.

#include "starling/core/encoding.hpp"
#include "starling/core/encodings/cartesian.hpp"
#include "starling/core/problem.hpp"

#include <cmath>
#include <limits>
#include <span>
#include <string>

namespace starling::testing {

// Sum of squares on [-5, 5]^D, minimum 0 at the origin.
struct Sphere {
    Bounds box;
    explicit Sphere(std::size_t dimension) : box(Bounds::uniform(dimension, -5.0, 5.0)) {}
    std::string name() const { return "test-sphere"; }
    std::size_t dimension() const { return box.size(); }
    const Bounds& bounds() const { return box; }
    double evaluate(std::span<const double> x) const {
        double s = 0.0;
        for (double v : x)
            s += v * v;
        return s;
    }
};

// A high-conditioned ellipsoid on [-100, 100]^D: sum 10^(6 i/(D-1)) x_i^2, minimum 0 at 0. Its
// cheap coordinates let an evolution strategy wander past the boundary.
struct Ellipsoid {
    Bounds box;
    explicit Ellipsoid(std::size_t dimension) : box(Bounds::uniform(dimension, -100.0, 100.0)) {}
    std::string name() const { return "test-ellipsoid"; }
    std::size_t dimension() const { return box.size(); }
    const Bounds& bounds() const { return box; }
    double evaluate(std::span<const double> x) const {
        double s = 0.0;
        for (std::size_t i = 0; i < x.size(); ++i)
            s += std::pow(10.0, 6.0 * double(i) / double(x.size() - 1)) * x[i] * x[i];
        return s;
    }
};

// Every point infeasible (+inf), the worst case for pagmo's tolerance exits.
struct AllInfinite {
    Bounds box;
    explicit AllInfinite(std::size_t dimension) : box(Bounds::uniform(dimension, -1.0, 1.0)) {}
    std::string name() const { return "test-all-infinite"; }
    std::size_t dimension() const { return box.size(); }
    const Bounds& bounds() const { return box; }
    double evaluate(std::span<const double>) const {
        return std::numeric_limits<double>::infinity();
    }
};

// Every point has the same finite penalty (a plateau).
struct Plateau {
    Bounds box;
    explicit Plateau(std::size_t dimension) : box(Bounds::uniform(dimension, -1.0, 1.0)) {}
    std::string name() const { return "test-plateau"; }
    std::size_t dimension() const { return box.size(); }
    const Bounds& bounds() const { return box; }
    double evaluate(std::span<const double>) const { return 1e6; }
};

// Genotype in [0, 1]^D, decision = lower + g (upper - lower): a non-identity encoding, to check
// that the bridge evaluates what the encoding decodes.
class UnitBox {
  public:
    explicit UnitBox(const EncodingContext& context)
        : decision_(context.decision_bounds),
          box_(Bounds::uniform(context.decision_bounds.size(), 0.0, 1.0)) {}
    std::string name() const { return "test-unit-box"; }
    const Bounds& genotype_bounds() const { return box_; }
    std::size_t decision_dimension() const { return decision_.size(); }
    std::string repair_rule() const { return "none"; }
    void decode(std::span<const double> g, std::span<double> x) const {
        for (std::size_t i = 0; i < g.size(); ++i) {
            const auto ii = Eigen::Index(i);
            x[i] = decision_.lower[ii] + g[i] * (decision_.upper[ii] - decision_.lower[ii]);
        }
    }

  private:
    Bounds decision_;
    Bounds box_;
};

inline AnyEncoding cartesian_for(const AnyProblem& problem) {
    return encodings::Cartesian(EncodingContext{problem.bounds(), std::nullopt});
}

}  // namespace starling::testing
