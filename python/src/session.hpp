#pragma once
// The registry the Python module works with: the built-in components, then every plugin loaded
// (the built-in plugins path_planning and pagmo, STARLING_PLUGIN_PATH, starling.load_plugin()).
// Each call takes a snapshot (a shared_ptr to an immutable registry) before it releases the GIL,
// so a plugin loaded from another Python thread meanwhile never changes a registry in use.

#include "starling/core/registry.hpp"

#include <filesystem>
#include <memory>
#include <mutex>

namespace starling::python {

class Session {
  public:
    static Session& instance();

    std::shared_ptr<const Registry> registry() const;
    // Loads one plugin library (starling::load_plugin: its errors name the file).
    void load_plugin(const std::filesystem::path& file);
    // The plugins a YAML file lists under `plugins:` (as the CLI loads them).
    void load_plugins_listed_in(const std::filesystem::path& yaml_file);

  private:
    Session();
    mutable std::mutex mutex_;
    std::shared_ptr<const Registry> current_;
};

}  // namespace starling::python
