#include "result_to_python.hpp"

#include "json_to_python.hpp"

#include <pybind11/numpy.h>

#include <algorithm>

namespace py = pybind11;

namespace starling::python {

namespace {

py::array_t<double> to_array(const Vector& v) {
    py::array_t<double> a(py::ssize_t(v.size()));
    std::copy(v.data(), v.data() + v.size(), a.mutable_data());
    return a;
}

}  // namespace

py::dict result_to_python(const RunResult& result) {
    py::dict terms;
    for (const CostTerm& t : result.evaluation.terms)
        terms[py::str(t.name)] = t.value;
    const auto n = py::ssize_t(result.trace.size());
    py::array_t<std::int64_t> iteration(n), evaluations(n);
    py::array_t<double> best(n);
    for (py::ssize_t i = 0; i < n; ++i) {
        const TracePoint& p = result.trace[std::size_t(i)];
        iteration.mutable_at(i) = std::int64_t(p.iteration);
        evaluations.mutable_at(i) = std::int64_t(p.evaluations);
        best.mutable_at(i) = p.best_fitness;
    }
    py::dict trace;
    trace["iteration"] = iteration;
    trace["evaluations"] = evaluations;
    trace["best"] = best;

    py::dict d;
    d["best_fitness"] = result.best_fitness;
    d["feasible"] = result.evaluation.feasible;
    d["violation"] = result.evaluation.violation;
    d["terms"] = terms;
    d["solution"] = json_to_python(result.solution);
    d["genotype"] = to_array(result.best_genotype);
    d["decision"] = to_array(result.best_decision);
    d["trace"] = trace;
    d["evaluations"] = result.evaluations;
    d["iterations"] = result.iterations;
    d["stop_reason"] = to_string(result.stop_reason);
    d["wall_seconds"] = result.wall_seconds;
    return d;
}

}  // namespace starling::python
