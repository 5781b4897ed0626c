#pragma once
// The one set of helpers every YAML reader uses (experiments, scenarios, plugins' files), so that
// a value at fault gets the same kind of error wherever it is: the file, the key and what was
// expected. None lets a yaml-cpp exception out; each turns it into a ConfigError.

#include "starling/core/error.hpp"
#include "starling/core/parameters.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>

namespace starling::yaml {

// The file parsed; a missing file or a syntax error names the file (and the line and column).
// `what` says what the file is meant to be ("scenario file", "file") in the not-found message.
YAML::Node load_file(const std::filesystem::path& file, const std::string& what = "file");

void require_map(const YAML::Node& node, const ConfigLocation& where);

// A mapping key's text. Keys that are mappings or lists (`{a: 1}: 2`, YAML allows them) are
// refused naming `where`, the mapping that holds them.
std::string key_text(const YAML::Node& key, const ConfigLocation& where);

// Refuses a key of `node` (a mapping) that is not in `allowed`, listing the allowed ones.
void check_keys(const YAML::Node& node, const std::set<std::string>& allowed,
                const ConfigLocation& where);

// A single value's text (not a mapping or a list).
std::string scalar(const YAML::Node& node, const ConfigLocation& where);

// A value converted by yaml-cpp; `expected` names the type in the error ("a real").
template <class T>
T number(const YAML::Node& node, const ConfigLocation& where, const char* expected);
extern template double number<double>(const YAML::Node&, const ConfigLocation&, const char*);
extern template long long number<long long>(const YAML::Node&, const ConfigLocation&, const char*);

// Bounds for `finite_real`: inclusive unless said otherwise.
struct Range {
    std::optional<double> min;
    bool min_exclusive = false;
    std::optional<double> max;
};

// A finite real within `range`.
double finite_real(const YAML::Node& node, const ConfigLocation& where, Range range = {});

// A whole number >= minimum, read exactly from its digits (seeds use all 64 bits, so no detour
// through double).
std::uint64_t whole_number(const YAML::Node& node, const ConfigLocation& where,
                           std::uint64_t minimum);

// A component's YAML map without its reserved keys (name, label, ...), each parameter converted
// to the type its spec asks for; an unknown key is refused naming it and the valid ones.
std::map<std::string, ParameterValue> read_parameters(const YAML::Node& node,
                                                      const ComponentInfo& info,
                                                      const std::set<std::string>& reserved,
                                                      const ConfigLocation& where);

}  // namespace starling::yaml
