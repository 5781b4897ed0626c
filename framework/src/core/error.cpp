#include "starling/core/error.hpp"

namespace starling {

ConfigLocation ConfigLocation::child(const std::string& name) const {
    return {file, key.empty() ? name : key + "." + name};
}

ConfigLocation ConfigLocation::index(std::size_t i) const {
    return {file, key + "[" + std::to_string(i) + "]"};
}

std::string ConfigLocation::describe() const {
    std::string where = file.empty() ? std::string("<input>") : file;
    if (!key.empty()) where += ": key '" + key + "'";
    return where;
}

ConfigError::ConfigError(const ConfigLocation& where, const std::string& message)
    : Error(where.describe() + ": " + message), where_(where) {}

}  // namespace starling
