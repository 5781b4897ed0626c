#pragma once
// Errors a user can act on. A ConfigError always says which file and key are at fault.

#include <stdexcept>
#include <string>

namespace starling {

class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Where in a configuration something was read: a file and a dotted key path ("algorithms[1].c1").
struct ConfigLocation {
    std::string file;
    std::string key;

    ConfigLocation child(const std::string& name) const;
    ConfigLocation index(std::size_t i) const;
    std::string describe() const;  // "file.yaml: key 'a.b'" or just the file
};

class ConfigError : public Error {
  public:
    ConfigError(const ConfigLocation& where, const std::string& message);
    const ConfigLocation& where() const { return where_; }

  private:
    ConfigLocation where_;
};

}  // namespace starling
