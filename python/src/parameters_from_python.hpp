#pragma once
// Keyword arguments -> the values of a component's parameters, checked by the framework's
// resolve_parameters (unknown names, ranges and choices give the same messages as YAML and the
// CLI's --set), and -> a Termination (iterations, evaluations, seconds, target).

#include "starling/core/error.hpp"
#include "starling/core/parameters.hpp"
#include "starling/core/termination.hpp"

#include <pybind11/pybind11.h>

namespace starling::python {

// Each value is converted to the type the component's parameter declares (an int where a real
// is expected is accepted; a bool is never an int). A name the component does not have is left
// to resolve_parameters, which lists the valid ones.
ParameterSet parameters_from_python(const ComponentInfo& info, const pybind11::dict& values,
                                    const ConfigLocation& where);

// Keys: iterations, evaluations (integers >= 1), seconds (> 0), target (a real); None is absent.
Termination termination_from_python(const pybind11::dict& values, const ConfigLocation& where);

}  // namespace starling::python
