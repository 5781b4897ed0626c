#include "starling/core/parameters.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <set>

namespace starling {

std::string to_string(ParameterType type) {
    switch (type) {
        case ParameterType::boolean:
            return "bool";
        case ParameterType::integer:
            return "int";
        case ParameterType::real:
            return "real";
        case ParameterType::text:
            return "string";
        case ParameterType::choice:
            return "choice";
        case ParameterType::real_list:
            return "list of reals";
    }
    return "?";
}

ParameterSpec real_parameter(std::string name, double default_value, std::optional<double> min,
                             std::optional<double> max, std::string help) {
    return {std::move(name), ParameterType::real, default_value, min, max, {}, std::move(help)};
}
ParameterSpec integer_parameter(std::string name, std::int64_t default_value,
                                std::optional<double> min, std::optional<double> max,
                                std::string help) {
    return {std::move(name), ParameterType::integer, default_value, min, max, {}, std::move(help)};
}
ParameterSpec boolean_parameter(std::string name, bool default_value, std::string help) {
    return {std::move(name), ParameterType::boolean, default_value, {}, {}, {}, std::move(help)};
}
ParameterSpec text_parameter(std::string name, std::optional<std::string> default_value,
                             std::string help) {
    ParameterSpec spec{std::move(name), ParameterType::text, {}, {}, {}, {}, std::move(help)};
    if (default_value) spec.default_value = *default_value;
    return spec;
}
ParameterSpec choice_parameter(std::string name, std::string default_value,
                               std::vector<std::string> choices, std::string help) {
    return {std::move(name),    ParameterType::choice, std::move(default_value), {}, {},
            std::move(choices), std::move(help)};
}
ParameterSpec real_list_parameter(std::string name,
                                  std::optional<std::vector<double>> default_value,
                                  std::string help) {
    ParameterSpec spec{std::move(name), ParameterType::real_list, {}, {}, {}, {}, std::move(help)};
    if (default_value) spec.default_value = *default_value;
    return spec;
}

const ParameterSpec* ComponentInfo::find(const std::string& parameter) const {
    for (const auto& p : parameters)
        if (p.name == parameter) return &p;
    return nullptr;
}

const ParameterValue& ParameterSet::value(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) throw Error("parameter '" + name + "' is not set");
    return it->second;
}
bool ParameterSet::boolean(const std::string& name) const {
    return std::get<bool>(value(name));
}
std::int64_t ParameterSet::integer(const std::string& name) const {
    return std::get<std::int64_t>(value(name));
}
double ParameterSet::real(const std::string& name) const {
    const auto& v = value(name);
    if (auto* i = std::get_if<std::int64_t>(&v)) return double(*i);
    return std::get<double>(v);
}
const std::string& ParameterSet::text(const std::string& name) const {
    return std::get<std::string>(value(name));
}
const std::vector<double>& ParameterSet::real_list(const std::string& name) const {
    return std::get<std::vector<double>>(value(name));
}

std::string format_value(const ParameterValue& value) {
    return std::visit(
        [](const auto& v) -> std::string {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, bool>)
                return v ? "true" : "false";
            else if constexpr (std::is_same_v<T, std::int64_t>)
                return std::to_string(v);
            else if constexpr (std::is_same_v<T, double>)
                return fmt::format("{}", v);
            else if constexpr (std::is_same_v<T, std::string>)
                return v;
            else
                return fmt::format("[{}]", fmt::join(v, ", "));
        },
        value);
}

namespace {

std::string expected_text(const ParameterSpec& spec) {
    std::string text = to_string(spec.type);
    if (spec.type == ParameterType::choice)
        text = fmt::format("one of {}", fmt::join(spec.choices, ", "));
    if (spec.min && spec.max)
        text += fmt::format(" in [{}, {}]", *spec.min, *spec.max);
    else if (spec.min)
        text += fmt::format(" >= {}", *spec.min);
    else if (spec.max)
        text += fmt::format(" <= {}", *spec.max);
    return text;
}

void check_value(const ParameterSpec& spec, const ParameterValue& value,
                 const ConfigLocation& where) {
    auto range_error = [&](const std::string& shown) {
        throw ConfigError(where, fmt::format("value {} is out of range: expected {}", shown,
                                             expected_text(spec)));
    };
    if (spec.type == ParameterType::integer || spec.type == ParameterType::real) {
        const double x = std::holds_alternative<std::int64_t>(value)
                             ? double(std::get<std::int64_t>(value))
                             : std::get<double>(value);
        if (!std::isfinite(x))
            throw ConfigError(where, fmt::format("value {} is not a finite number", x));
        if ((spec.min && x < *spec.min) || (spec.max && x > *spec.max))
            range_error(format_value(value));
    }
    if (spec.type == ParameterType::choice) {
        const auto& s = std::get<std::string>(value);
        if (std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end())
            throw ConfigError(where, fmt::format("unknown value '{}': expected one of {}", s,
                                                 fmt::join(spec.choices, ", ")));
    }
}

ParameterValue convert_scalar(const ParameterSpec& spec, const std::string& text,
                              const ConfigLocation& where) {
    auto wrong = [&]() -> ParameterValue {
        throw ConfigError(where, fmt::format("cannot read '{}' as {}", text, expected_text(spec)));
    };
    try {
        switch (spec.type) {
            case ParameterType::boolean:
                if (text == "true" || text == "yes" || text == "on") return true;
                if (text == "false" || text == "no" || text == "off") return false;
                return wrong();
            case ParameterType::integer: {
                std::size_t used = 0;
                const long long v = std::stoll(text, &used);
                if (used != text.size()) {
                    // Accept 1e5 or 100.0 when it is a whole number.
                    const double d = std::stod(text, &used);
                    if (used != text.size() || d != std::floor(d) || std::abs(d) > 9.0e15)
                        return wrong();
                    return std::int64_t(d);
                }
                return std::int64_t(v);
            }
            case ParameterType::real: {
                std::size_t used = 0;
                const double v = std::stod(text, &used);
                if (used != text.size()) return wrong();
                return v;
            }
            case ParameterType::text:
            case ParameterType::choice:
                return text;
            case ParameterType::real_list:
                return wrong();
        }
    } catch (const std::invalid_argument&) {
        return wrong();
    } catch (const std::out_of_range&) {
        return wrong();
    }
    return wrong();
}

}  // namespace

ParameterValue parameter_from_text(const ParameterSpec& spec, const std::string& text,
                                   const ConfigLocation& where) {
    ParameterValue v;
    if (spec.type == ParameterType::real_list) {
        std::vector<double> list;
        std::string item;
        std::string body = text;
        if (!body.empty() && body.front() == '[') body = body.substr(1);
        if (!body.empty() && body.back() == ']') body.pop_back();
        ParameterSpec element = spec;
        element.type = ParameterType::real;
        std::size_t start = 0;
        while (start <= body.size() && !body.empty()) {
            const auto comma = body.find(',', start);
            std::string part =
                body.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
            part.erase(0, part.find_first_not_of(' '));
            part.erase(part.find_last_not_of(' ') + 1);
            list.push_back(std::get<double>(convert_scalar(element, part, where)));
            if (comma == std::string::npos) break;
            start = comma + 1;
        }
        v = list;
    } else {
        v = convert_scalar(spec, text, where);
    }
    check_value(spec, v, where);
    return v;
}

ParameterValue parameter_from_yaml(const ParameterSpec& spec, const YAML::Node& node,
                                   const ConfigLocation& where) {
    if (spec.type == ParameterType::real_list) {
        if (!node.IsSequence())
            throw ConfigError(where, "expected a list of reals, e.g. [1.0, 2.0]");
        std::vector<double> list;
        ParameterSpec element = spec;
        element.type = ParameterType::real;
        for (std::size_t i = 0; i < node.size(); ++i) {
            if (!node[i].IsScalar()) throw ConfigError(where.index(i), "expected a real number");
            list.push_back(
                std::get<double>(convert_scalar(element, node[i].Scalar(), where.index(i))));
        }
        return list;
    }
    if (!node.IsScalar())
        throw ConfigError(where, fmt::format("expected a single value ({})", expected_text(spec)));
    ParameterValue v = convert_scalar(spec, node.Scalar(), where);
    check_value(spec, v, where);
    return v;
}

ParameterSet resolve_parameters(const ComponentInfo& info,
                                const std::map<std::string, ParameterValue>& given,
                                const ConfigLocation& where) {
    ParameterSet set;
    for (const auto& [name, value] : given) {
        const ParameterSpec* spec = info.find(name);
        if (!spec) {
            std::vector<std::string> names;
            for (const auto& p : info.parameters)
                names.push_back(p.name);
            throw ConfigError(
                where.child(name),
                fmt::format("'{}' has no parameter '{}'; its parameters are: {}", info.name, name,
                            names.empty() ? std::string("(none)")
                                          : fmt::format("{}", fmt::join(names, ", "))));
        }
        ParameterValue v = value;
        // Integers are accepted where reals are expected.
        if (spec->type == ParameterType::real && std::holds_alternative<std::int64_t>(v))
            v = double(std::get<std::int64_t>(v));
        check_value(*spec, v, where.child(name));
        set.set(name, std::move(v));
    }
    for (const auto& spec : info.parameters) {
        if (set.has(spec.name)) continue;
        if (!spec.default_value)
            throw ConfigError(where, fmt::format("'{}' needs parameter '{}' ({}): {}", info.name,
                                                 spec.name, expected_text(spec), spec.help));
        set.set(spec.name, *spec.default_value);
    }
    return set;
}

nlohmann::json to_json(const ParameterValue& value) {
    return std::visit([](const auto& v) { return nlohmann::json(v); }, value);
}

nlohmann::json to_json(const ParameterSet& set) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [name, value] : set.values())
        j[name] = to_json(value);
    return j;
}

nlohmann::json to_json(const ParameterSpec& spec) {
    nlohmann::json j{{"name", spec.name}, {"type", to_string(spec.type)}, {"help", spec.help}};
    j["default"] = spec.default_value ? to_json(*spec.default_value) : nlohmann::json(nullptr);
    j["required"] = !spec.default_value.has_value();
    if (spec.min) j["min"] = *spec.min;
    if (spec.max) j["max"] = *spec.max;
    if (!spec.choices.empty()) j["choices"] = spec.choices;
    return j;
}

nlohmann::json to_json(const ComponentInfo& info) {
    nlohmann::json params = nlohmann::json::array();
    for (const auto& p : info.parameters)
        params.push_back(to_json(p));
    return {{"name", info.name}, {"summary", info.summary}, {"parameters", params}};
}

namespace {

ParameterType parameter_type_named(const std::string& name) {
    for (const auto type : {ParameterType::boolean, ParameterType::integer, ParameterType::real,
                            ParameterType::text, ParameterType::choice, ParameterType::real_list})
        if (to_string(type) == name) return type;
    throw Error(fmt::format("unknown parameter type '{}'", name));
}

ParameterValue value_of_type(ParameterType type, const nlohmann::json& j) {
    switch (type) {
        case ParameterType::boolean:
            return j.get<bool>();
        case ParameterType::integer:
            return j.get<std::int64_t>();
        case ParameterType::real:
            return j.get<double>();
        case ParameterType::text:
        case ParameterType::choice:
            return j.get<std::string>();
        case ParameterType::real_list:
            return j.get<std::vector<double>>();
    }
    throw Error("unknown parameter type");
}

}  // namespace

ParameterSpec parameter_spec_from_json(const nlohmann::json& j) {
    ParameterSpec spec;
    spec.name = j.at("name").get<std::string>();
    spec.type = parameter_type_named(j.at("type").get<std::string>());
    spec.help = j.at("help").get<std::string>();
    if (!j.at("required").get<bool>())
        spec.default_value = value_of_type(spec.type, j.at("default"));
    if (j.contains("min")) spec.min = j.at("min").get<double>();
    if (j.contains("max")) spec.max = j.at("max").get<double>();
    if (j.contains("choices")) spec.choices = j.at("choices").get<std::vector<std::string>>();
    return spec;
}

ComponentInfo component_info_from_json(const nlohmann::json& j) {
    ComponentInfo info{j.at("name").get<std::string>(), j.at("summary").get<std::string>(), {}};
    for (const nlohmann::json& p : j.at("parameters"))
        info.parameters.push_back(parameter_spec_from_json(p));
    return info;
}

}  // namespace starling
