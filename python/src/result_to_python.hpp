#pragma once
// A RunResult (starling::solve) as a Python dict with numpy arrays: the same fields, names and
// null-for-infinity rules as a runs.jsonl record (docs/results-format.md), except that infinite
// numbers stay float('inf') and arrays are numpy arrays.

#include "starling/core/solve.hpp"

#include <pybind11/pybind11.h>

namespace starling::python {

pybind11::dict result_to_python(const RunResult& result);

}  // namespace starling::python
