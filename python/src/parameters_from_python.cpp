#include "parameters_from_python.hpp"

#include <fmt/format.h>

#include <cmath>

namespace py = pybind11;

namespace starling::python {

namespace {

std::string python_type(const py::handle& value) {
    return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

bool is_integer(const py::handle& value) {
    return !py::isinstance<py::bool_>(value) &&
           (py::isinstance<py::int_>(value) || py::hasattr(value, "__index__"));  // numpy integers
}

bool is_real(const py::handle& value) {
    return is_integer(value) || py::isinstance<py::float_>(value) ||
           (!py::isinstance<py::bool_>(value) && py::hasattr(value, "__float__") &&
            !py::isinstance<py::str>(value));
}

ParameterValue convert(const ParameterSpec& spec, const py::handle& value,
                       const ConfigLocation& where) {
    auto wrong = [&](const char* expected) {
        return ConfigError(where,
                           fmt::format("expected {}, got {} ({})", expected,
                                       py::repr(value).cast<std::string>(), python_type(value)));
    };
    switch (spec.type) {
        case ParameterType::boolean:
            if (!py::isinstance<py::bool_>(value)) throw wrong("True or False");
            return value.cast<bool>();
        case ParameterType::integer:
            if (!is_integer(value)) throw wrong("an integer");
            return value.cast<std::int64_t>();
        case ParameterType::real:
            if (!is_real(value)) throw wrong("a real number");
            return value.cast<double>();
        case ParameterType::text:
        case ParameterType::choice:
            if (!py::isinstance<py::str>(value)) throw wrong("a string");
            return value.cast<std::string>();
        case ParameterType::real_list: {
            if (py::isinstance<py::str>(value) || !py::hasattr(value, "__iter__"))
                throw wrong("a list of real numbers");
            std::vector<double> list;
            std::size_t i = 0;
            for (const auto& item : value) {
                if (!is_real(item))
                    throw ConfigError(where.index(i),
                                      fmt::format("expected a real number, got {}",
                                                  py::repr(item).cast<std::string>()));
                list.push_back(item.cast<double>());
                ++i;
            }
            return list;
        }
    }
    throw wrong("a value");
}

}  // namespace

ParameterSet parameters_from_python(const ComponentInfo& info, const py::dict& values,
                                    const ConfigLocation& where) {
    std::map<std::string, ParameterValue> given;
    for (const auto& [key, value] : values) {
        const std::string name = py::str(key).cast<std::string>();
        if (value.is_none()) continue;  // None: the default
        const ParameterSpec* spec = info.find(name);
        if (!spec) {
            given[name] = false;  // resolve_parameters reports the unknown name
            continue;
        }
        given[name] = convert(*spec, value, where.child(name));
    }
    return resolve_parameters(info, given, where);
}

Termination termination_from_python(const py::dict& values, const ConfigLocation& where) {
    Termination t;
    for (const auto& [key, value] : values) {
        const std::string name = py::str(key).cast<std::string>();
        if (value.is_none()) continue;
        const ConfigLocation at = where.child(name);
        if (name == "iterations" || name == "evaluations") {
            if (!is_integer(value) || value.cast<std::int64_t>() < 1)
                throw ConfigError(at, fmt::format("expected an integer >= 1, got {}",
                                                  py::repr(value).cast<std::string>()));
            (name == "iterations" ? t.iterations : t.evaluations) =
                std::uint64_t(value.cast<std::int64_t>());
        } else if (name == "seconds" || name == "target") {
            if (!is_real(value))
                throw ConfigError(at, fmt::format("expected a real number, got {}",
                                                  py::repr(value).cast<std::string>()));
            const double x = value.cast<double>();
            if (!std::isfinite(x) || (name == "seconds" && x <= 0.0))
                throw ConfigError(at, fmt::format("expected a {} number, got {}",
                                                  name == "seconds" ? "positive" : "finite",
                                                  py::repr(value).cast<std::string>()));
            (name == "seconds" ? t.seconds : t.target) = x;
        } else {
            throw ConfigError(at,
                              "not a termination limit; expected iterations, evaluations, "
                              "seconds or target");
        }
    }
    return t;
}

}  // namespace starling::python
