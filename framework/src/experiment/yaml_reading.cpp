#include "starling/experiment/yaml_reading.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>

namespace starling::yaml {

YAML::Node load_file(const std::filesystem::path& file, const std::string& what) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
        throw ConfigError({file.string(), ""}, fmt::format("{} not found", what));
    try {
        return YAML::LoadFile(file.string());
    } catch (const YAML::Exception& e) {
        throw ConfigError({file.string(), ""},
                          fmt::format("not valid YAML (line {}, column {}): {}", e.mark.line + 1,
                                      e.mark.column + 1, e.msg));
    }
}

void require_map(const YAML::Node& node, const ConfigLocation& where) {
    if (!node.IsMap()) throw ConfigError(where, "expected a mapping of keys to values");
}

std::string key_text(const YAML::Node& key, const ConfigLocation& where) {
    if (!key.IsScalar())
        throw ConfigError(where, fmt::format("a key at line {}, column {} is a {}; keys are "
                                             "single words (did a '{{' or '[' go astray?)",
                                             key.Mark().line + 1, key.Mark().column + 1,
                                             key.IsMap() ? "mapping" : "list or empty value"));
    return key.Scalar();
}

void check_keys(const YAML::Node& node, const std::set<std::string>& allowed,
                const ConfigLocation& where) {
    for (const auto& kv : node) {
        const std::string key = key_text(kv.first, where);
        if (!allowed.count(key))
            throw ConfigError(where.child(key), fmt::format("unknown key; expected one of: {}",
                                                            fmt::join(allowed, ", ")));
    }
}

std::string scalar(const YAML::Node& node, const ConfigLocation& where) {
    if (!node.IsScalar()) throw ConfigError(where, "expected a single value");
    return node.Scalar();
}

template <class T>
T number(const YAML::Node& node, const ConfigLocation& where, const char* expected) {
    const std::string text = scalar(node, where);
    try {
        return node.as<T>();
    } catch (const YAML::Exception&) {
        throw ConfigError(where, fmt::format("cannot read '{}' as {}", text, expected));
    }
}
template double number<double>(const YAML::Node&, const ConfigLocation&, const char*);
template long long number<long long>(const YAML::Node&, const ConfigLocation&, const char*);

double finite_real(const YAML::Node& node, const ConfigLocation& where, Range range) {
    const std::string text = scalar(node, where);
    double v = 0.0;
    try {
        v = node.as<double>();
    } catch (const YAML::Exception&) {
        throw ConfigError(where, fmt::format("cannot read '{}' as a number", text));
    }
    if (!std::isfinite(v))
        throw ConfigError(where, fmt::format("expected a finite number, got {}", text));
    if (range.min && (range.min_exclusive ? !(v > *range.min) : !(v >= *range.min)))
        throw ConfigError(where, fmt::format("expected a number {} {}, got {}",
                                             range.min_exclusive ? ">" : ">=", *range.min, text));
    if (range.max && !(v <= *range.max))
        throw ConfigError(where, fmt::format("expected a number <= {}, got {}", *range.max, text));
    return v;
}

std::uint64_t whole_number(const YAML::Node& node, const ConfigLocation& where,
                           std::uint64_t minimum) {
    const std::string text = scalar(node, where);
    const std::string expected = fmt::format("expected a whole number >= {}", minimum);
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
        throw ConfigError(where, fmt::format("{}, got '{}'", expected, text));
    std::uint64_t value = 0;
    try {
        value = std::stoull(text, nullptr, 10);
    } catch (const std::exception&) {
        throw ConfigError(where, fmt::format("{} below 2^64, got '{}'", expected, text));
    }
    if (value < minimum) throw ConfigError(where, fmt::format("{}, got '{}'", expected, text));
    return value;
}

std::map<std::string, ParameterValue> read_parameters(const YAML::Node& node,
                                                      const ComponentInfo& info,
                                                      const std::set<std::string>& reserved,
                                                      const ConfigLocation& where) {
    std::map<std::string, ParameterValue> given;
    for (const auto& kv : node) {
        const std::string key = key_text(kv.first, where);
        if (reserved.count(key)) continue;
        const ParameterSpec* spec = info.find(key);
        if (!spec) {
            std::vector<std::string> names(reserved.begin(), reserved.end());
            for (const auto& p : info.parameters)
                names.push_back(p.name);
            throw ConfigError(where.child(key),
                              fmt::format("'{}' has no parameter '{}'; expected one of: {}",
                                          info.name, key, fmt::join(names, ", ")));
        }
        given[key] = parameter_from_yaml(*spec, kv.second, where.child(key));
    }
    return given;
}

}  // namespace starling::yaml
