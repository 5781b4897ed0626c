#pragma once
// Basic value types shared by every layer: vectors, boxes, evaluations.

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace starling {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
// A population is a matrix with one column per individual (structure of arrays, column-major,
// so each individual is a contiguous span). Views let an optimizer pass the first k columns.
using MatrixView = Eigen::Ref<const Matrix>;
using MatrixOut = Eigen::Ref<Matrix>;

inline std::span<const double> column(const MatrixView& m, Eigen::Index j) {
    return {m.col(j).data(), static_cast<std::size_t>(m.rows())};
}
inline std::span<double> column(MatrixOut& m, Eigen::Index j) {
    return {m.col(j).data(), static_cast<std::size_t>(m.rows())};
}
inline std::span<const double> as_span(const Vector& v) {
    return {v.data(), static_cast<std::size_t>(v.size())};
}
inline std::span<double> as_span(Vector& v) {
    return {v.data(), static_cast<std::size_t>(v.size())};
}

// An axis-aligned box [lower, upper] in some space (decision or genotype).
struct Bounds {
    Vector lower;
    Vector upper;

    Bounds() = default;
    Bounds(Vector lo, Vector hi);
    static Bounds uniform(std::size_t dimension, double lo, double hi);

    std::size_t size() const { return static_cast<std::size_t>(lower.size()); }
    double width(std::size_t i) const { return upper[Eigen::Index(i)] - lower[Eigen::Index(i)]; }
    bool contains(std::span<const double> x) const;
    // Clamps each coordinate into the box, in place.
    void clamp(std::span<double> x) const;
};

// One named term of a cost (for reports: F1..F4 of the path model, or "error" for a benchmark).
struct CostTerm {
    std::string name;
    double value = 0.0;
};

// A full evaluation: the fitness (the cost of a feasible solution, +inf for an infeasible
// one), whether the solution is feasible, the named terms it is made of and how far it is from
// feasible (the constraint violation, 0 when feasible or when the problem cannot measure it).
struct Evaluation {
    double fitness = 0.0;
    bool feasible = true;
    std::vector<CostTerm> terms;
    double violation = 0.0;
};

// Where a chain of points starts and where it is heading. A problem whose decision vector is a
// sequence of points (a path) offers this so that chained encodings can build their search box
// (the paper's magnitude and azimuth limits) from it.
struct ChainAnchor {
    Vector origin;  // the point before the first decision point (the start of a path)
    Vector target;  // where the chain should end (the goal); used for the step and bearing limits
    std::size_t point_dimension = 3;
    // The azimuth convention the problem was modelled with: "" (no preference), "standard" or
    // "reference" (the paper's public code; see encodings/spherical_chain.hpp).
    std::string azimuth_convention;
};

// The known global optimum of a benchmark problem, when there is one.
struct KnownOptimum {
    double value = 0.0;
    std::optional<Vector> location;
};

}  // namespace starling
