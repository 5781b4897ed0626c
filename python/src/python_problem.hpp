#pragma once
// A Python object as a starling Problem, so any optimizer and encoding runs on a user's own
// objective. The object (usually a subclass of starling.Problem) gives:
//   lower, upper         the box (sequences of floats, one per variable);
//   name                 optional, a string (default: the class's name);
//   evaluate(x)          x a 1-D numpy array -> a float (minimised), and/or
//   evaluate_batch(X)    X a 2-D numpy array, one row per solution -> one float per row;
//   anchor               optional (origin, target[, point_dimension]) for chained encodings.
// Every call into Python holds the GIL, which the module releases while an optimizer runs.
// Copies share the Python object (AnyProblem copies are cheap and need no GIL).

#include "starling/problem.hpp"

#include <pybind11/pybind11.h>

#include <memory>
#include <optional>
#include <string>

namespace starling::python {

class PythonProblem {
  public:
    // Reads and checks the box (errors name the attribute); needs the GIL.
    explicit PythonProblem(pybind11::object problem);

    std::string name() const { return name_; }
    std::size_t dimension() const { return bounds_.size(); }
    const Bounds& bounds() const { return bounds_; }
    double evaluate(std::span<const double> x) const;
    void evaluate_batch(const MatrixView& X, std::span<double> out) const;
    std::optional<ChainAnchor> anchor() const { return anchor_; }

  private:
    std::shared_ptr<pybind11::object> object_;  // released under the GIL
    std::string name_;
    Bounds bounds_;
    bool has_batch_ = false;
    bool has_single_ = false;
    std::optional<ChainAnchor> anchor_;
};

}  // namespace starling::python
