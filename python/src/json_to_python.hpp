#pragma once
// nlohmann::json -> Python objects: null None, booleans, integers, floats, strings, lists, dicts.

#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

namespace starling::python {

pybind11::object json_to_python(const nlohmann::json& value);

}  // namespace starling::python
