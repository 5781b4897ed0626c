#pragma once
// Described, validated parameters. Every component (algorithm, problem, encoding) lists its
// parameters once, with type, default, range and a one-line meaning; YAML input is checked
// against that list and `starling list` prints it.

#include "starling/core/error.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace YAML {
class Node;
}

namespace starling {

enum class ParameterType { boolean, integer, real, text, choice, real_list };
std::string to_string(ParameterType type);

using ParameterValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>>;

struct ParameterSpec {
    std::string name;
    ParameterType type = ParameterType::real;
    // No default means the parameter is required.
    std::optional<ParameterValue> default_value;
    std::optional<double> min;         // inclusive, for integer and real
    std::optional<double> max;         // inclusive, for integer and real
    std::vector<std::string> choices;  // for choice
    std::string help;
};

// Shorthands for writing parameter lists.
ParameterSpec real_parameter(std::string name, double default_value, std::optional<double> min,
                             std::optional<double> max, std::string help);
ParameterSpec integer_parameter(std::string name, std::int64_t default_value,
                                std::optional<double> min, std::optional<double> max,
                                std::string help);
ParameterSpec boolean_parameter(std::string name, bool default_value, std::string help);
ParameterSpec text_parameter(std::string name, std::optional<std::string> default_value,
                             std::string help);
ParameterSpec choice_parameter(std::string name, std::string default_value,
                               std::vector<std::string> choices, std::string help);
ParameterSpec real_list_parameter(std::string name,
                                  std::optional<std::vector<double>> default_value,
                                  std::string help);

// What a component is: its registered name, one line on what it does, and its parameters.
struct ComponentInfo {
    std::string name;
    std::string summary;
    std::vector<ParameterSpec> parameters;

    const ParameterSpec* find(const std::string& parameter) const;
};

// A complete, validated set of values: every parameter of the component has a value.
class ParameterSet {
  public:
    ParameterSet() = default;

    bool has(const std::string& name) const { return values_.count(name) != 0; }
    const ParameterValue& value(const std::string& name) const;
    bool boolean(const std::string& name) const;
    std::int64_t integer(const std::string& name) const;
    double real(const std::string& name) const;              // an integer value is widened
    const std::string& text(const std::string& name) const;  // text and choice
    const std::vector<double>& real_list(const std::string& name) const;

    void set(const std::string& name, ParameterValue value) { values_[name] = std::move(value); }
    const std::map<std::string, ParameterValue>& values() const { return values_; }

  private:
    std::map<std::string, ParameterValue> values_;
};

// Fills defaults and checks a user's values against the spec. `given` holds the user's values,
// already converted; every error names `where` and the parameter.
ParameterSet resolve_parameters(const ComponentInfo& info,
                                const std::map<std::string, ParameterValue>& given,
                                const ConfigLocation& where);

// Reads one YAML scalar or sequence as the spec's type (errors name `where`).
ParameterValue parameter_from_yaml(const ParameterSpec& spec, const YAML::Node& node,
                                   const ConfigLocation& where);
// Reads "value" text as given on a command line (--set key=value).
ParameterValue parameter_from_text(const ParameterSpec& spec, const std::string& text,
                                   const ConfigLocation& where);

// JSON forms, for `starling list --json` and result manifests.
nlohmann::json to_json(const ParameterValue& value);
nlohmann::json to_json(const ParameterSet& set);
nlohmann::json to_json(const ParameterSpec& spec);
nlohmann::json to_json(const ComponentInfo& info);
// The inverses of the last two (plugin manifests read components back with them); they throw
// on anything those do not write.
ParameterSpec parameter_spec_from_json(const nlohmann::json& j);
ComponentInfo component_info_from_json(const nlohmann::json& j);
std::string format_value(const ParameterValue& value);

}  // namespace starling
