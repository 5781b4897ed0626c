#pragma once
// A Python object as a starling Problem, so any optimizer and encoding runs on a user's own
// objective. The object (usually a subclass of starling.Problem) gives:
//   lower, upper         the box (sequences of floats, one per variable);
//   name                 optional, a string (default: the class's name);
//   evaluate(x)          x a 1-D numpy array -> a float (minimised), and/or
//   evaluate_batch(X)    X a 2-D numpy array, one row per solution -> one float per row;
//   evaluate_constrained(x)   optional: x -> (cost, violation), violation >= 0 and 0 when
//                        feasible; the run's constraint rule (deb, death, penalty) then
//                        compares solutions (ConstrainedPythonProblem below);
//   anchor               optional (origin, target[, point_dimension]) for chained encodings.
// Every call into Python holds the GIL, which the module releases while an optimizer runs.
// Copies share the Python object (AnyProblem copies are cheap and need no GIL).

#include "starling/core/problem.hpp"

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

  protected:
    // Calls evaluate_constrained(x); the caller holds the GIL.
    ConstrainedCost call_constrained(std::span<const double> x) const;

  private:
    std::shared_ptr<pybind11::object> object_;  // released under the GIL
    std::string name_;
    Bounds bounds_;
    bool has_batch_ = false;
    bool has_single_ = false;
    bool has_constrained_ = false;
    std::optional<ChainAnchor> anchor_;
};

// A Python problem with evaluate_constrained(x): the same, plus the cost and the violation the
// Run judges by its constraint rule (problem.hpp: evaluate_constrained). Without evaluate(x),
// its evaluate is the death-penalised cost (+inf when infeasible), as problem.hpp asks.
class ConstrainedPythonProblem : public PythonProblem {
  public:
    using PythonProblem::PythonProblem;
    ConstrainedCost evaluate_constrained(std::span<const double> x) const;
    void evaluate_constrained_batch(const MatrixView& X, std::span<ConstrainedCost> out) const;
};

}  // namespace starling::python
