#pragma once
// nlohmann::json -> Python objects: null None, booleans, integers, floats, strings, lists, dicts.

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace starling::python {

pybind11::object json_to_python(const nlohmann::json& value);

}  // namespace starling::python
