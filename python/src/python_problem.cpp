#include "python_problem.hpp"

#include "starling/core/error.hpp"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace py = pybind11;

namespace starling::python {

namespace {

Vector vector_attribute(const py::object& owner, const char* attribute, const std::string& name) {
    if (!py::hasattr(owner, attribute))
        throw Error(fmt::format("problem '{}': no attribute '{}' (the box: one bound per variable)",
                                name, attribute));
    py::array_t<double, py::array::c_style | py::array::forcecast> values;
    try {
        values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
            owner.attr(attribute));
    } catch (const py::error_already_set&) {
        values = {};
    }
    if (!values || values.ndim() != 1)
        throw Error(
            fmt::format("problem '{}': '{}' must be a 1-D sequence of numbers", name, attribute));
    Vector v(values.shape(0));
    std::memcpy(v.data(), values.data(), sizeof(double) * std::size_t(v.size()));
    return v;
}

double fitness_from(const py::handle& value, const std::string& name) {
    try {
        return value.cast<double>();
    } catch (const py::cast_error&) {
        throw Error(fmt::format("problem '{}': evaluate(x) returned {}, not a number", name,
                                py::repr(value).cast<std::string>()));
    }
}

}  // namespace

PythonProblem::PythonProblem(py::object problem)
    : object_(new py::object(std::move(problem)), [](py::object* o) {
          py::gil_scoped_acquire gil;
          delete o;
      }) {
    const py::object& p = *object_;
    name_ = py::hasattr(p, "name") && py::isinstance<py::str>(p.attr("name"))
                ? p.attr("name").cast<std::string>()
                : py::str(py::type::handle_of(p).attr("__name__")).cast<std::string>();
    Vector lower = vector_attribute(p, "lower", name_);
    Vector upper = vector_attribute(p, "upper", name_);
    if (lower.size() == 0) throw Error(fmt::format("problem '{}': the box is empty", name_));
    if (lower.size() != upper.size())
        throw Error(fmt::format("problem '{}': lower has {} values and upper {}", name_,
                                lower.size(), upper.size()));
    for (Eigen::Index i = 0; i < lower.size(); ++i)
        if (!std::isfinite(lower[i]) || !std::isfinite(upper[i]) || lower[i] > upper[i])
            throw Error(
                fmt::format("problem '{}': variable {} has the bounds [{}, {}]: expected "
                            "finite numbers with lower <= upper",
                            name_, i, lower[i], upper[i]));
    bounds_ = Bounds(std::move(lower), std::move(upper));
    has_batch_ = py::hasattr(p, "evaluate_batch") && !p.attr("evaluate_batch").is_none();
    has_single_ = py::hasattr(p, "evaluate") && !p.attr("evaluate").is_none();
    has_constrained_ =
        py::hasattr(p, "evaluate_constrained") && !p.attr("evaluate_constrained").is_none();
    if (!has_batch_ && !has_single_ && !has_constrained_)
        throw Error(
            fmt::format("problem '{}': define evaluate(x), evaluate_batch(X) or "
                        "evaluate_constrained(x)",
                        name_));
    if (py::hasattr(p, "anchor") && !p.attr("anchor").is_none()) {
        const py::tuple a = p.attr("anchor").cast<py::tuple>();
        if (a.size() < 2 || a.size() > 3)
            throw Error(
                fmt::format("problem '{}': anchor must be (origin, target[, point "
                            "dimension])",
                            name_));
        py::object holder = py::module_::import("types").attr("SimpleNamespace")(
            py::arg("origin") = a[0], py::arg("target") = a[1]);
        ChainAnchor anchor;
        anchor.origin = vector_attribute(holder, "origin", name_);
        anchor.target = vector_attribute(holder, "target", name_);
        anchor.point_dimension = a.size() == 3 ? a[2].cast<std::size_t>() : anchor.origin.size();
        if (anchor.target.size() != anchor.origin.size() || anchor.point_dimension == 0 ||
            std::size_t(anchor.origin.size()) != anchor.point_dimension ||
            dimension() % anchor.point_dimension != 0)
            throw Error(
                fmt::format("problem '{}': anchor's origin and target must be points of "
                            "the dimension that divides the problem's {}",
                            name_, dimension()));
        anchor_ = std::move(anchor);
    }
}

double PythonProblem::evaluate(std::span<const double> x) const {
    if (!has_single_ && !has_batch_) {  // only evaluate_constrained: the death penalty
        py::gil_scoped_acquire gil;
        const ConstrainedCost c = call_constrained(x);
        return c.violation == 0.0 ? c.cost : std::numeric_limits<double>::infinity();
    }
    if (!has_single_) {
        double f = 0.0;
        evaluate_batch(MatrixView(Eigen::Map<const Matrix>(x.data(), Eigen::Index(x.size()), 1)),
                       std::span<double>(&f, 1));
        return f;
    }
    py::gil_scoped_acquire gil;
    py::array_t<double> array(py::ssize_t(x.size()));
    std::memcpy(array.mutable_data(), x.data(), sizeof(double) * x.size());
    return fitness_from(object_->attr("evaluate")(array), name_);
}

void PythonProblem::evaluate_batch(const MatrixView& X, std::span<double> out) const {
    if (!has_single_ && !has_batch_) {
        for (Eigen::Index j = 0; j < X.cols(); ++j)
            out[std::size_t(j)] = evaluate(column(X, j));
        return;
    }
    py::gil_scoped_acquire gil;
    const auto rows = py::ssize_t(X.cols());
    const auto cols = py::ssize_t(X.rows());
    if (!has_batch_) {
        const py::object evaluate = object_->attr("evaluate");
        py::array_t<double> array(cols);
        for (Eigen::Index j = 0; j < X.cols(); ++j) {
            // A fresh array per call: the user's function may keep what it is given.
            array = py::array_t<double>(cols);
            std::memcpy(array.mutable_data(), X.col(j).data(), sizeof(double) * std::size_t(cols));
            out[std::size_t(j)] = fitness_from(evaluate(array), name_);
        }
        return;
    }
    py::array_t<double> matrix({rows, cols});
    for (Eigen::Index j = 0; j < X.cols(); ++j)
        std::memcpy(matrix.mutable_data(py::ssize_t(j), 0), X.col(j).data(),
                    sizeof(double) * std::size_t(cols));
    const py::object returned = object_->attr("evaluate_batch")(matrix);
    py::array_t<double, py::array::c_style | py::array::forcecast> values;
    try {
        values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(returned);
    } catch (const py::error_already_set&) {
        values = {};
    }
    if (!values || values.ndim() != 1 || values.shape(0) != rows)
        throw Error(
            fmt::format("problem '{}': evaluate_batch(X) with {} rows returned {}: "
                        "expected {} numbers, one per row",
                        name_, rows, py::repr(returned).cast<std::string>(), rows));
    std::memcpy(out.data(), values.data(), sizeof(double) * std::size_t(rows));
}

ConstrainedCost PythonProblem::call_constrained(std::span<const double> x) const {
    py::array_t<double> array(py::ssize_t(x.size()));
    std::memcpy(array.mutable_data(), x.data(), sizeof(double) * x.size());
    const py::object returned = object_->attr("evaluate_constrained")(array);
    ConstrainedCost c;
    try {
        const auto pair = returned.cast<std::pair<double, double>>();
        c = {pair.first, pair.second};
    } catch (const py::cast_error&) {
        throw Error(
            fmt::format("problem '{}': evaluate_constrained(x) returned {}: expected "
                        "(cost, violation)",
                        name_, py::repr(returned).cast<std::string>()));
    }
    if (c.violation < 0.0)
        throw Error(
            fmt::format("problem '{}': evaluate_constrained(x) returned the violation {}: "
                        "expected >= 0 (0: feasible)",
                        name_, c.violation));
    return c;
}

ConstrainedCost ConstrainedPythonProblem::evaluate_constrained(std::span<const double> x) const {
    py::gil_scoped_acquire gil;
    return call_constrained(x);
}

void ConstrainedPythonProblem::evaluate_constrained_batch(const MatrixView& X,
                                                          std::span<ConstrainedCost> out) const {
    py::gil_scoped_acquire gil;  // once for the whole batch
    for (Eigen::Index j = 0; j < X.cols(); ++j)
        out[std::size_t(j)] = call_constrained(column(X, j));
}

}  // namespace starling::python
