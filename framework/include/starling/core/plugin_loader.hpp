#pragma once
// Loading plugin libraries at run time. Every failure (not a shared library, no entry point,
// another ABI, a name that collides with one already registered) is a starling::Error that
// names the file and the cause; the registry is left as it was before the failing plugin.

#include "starling/core/registry.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace starling {

struct LoadedPlugin {
    std::string path;               // canonical
    std::string name;               // the plugin's own name (STARLING_PLUGIN)
    std::string framework_version;  // the starling it was built against (= this one)
};

// Loads one plugin library and registers its components (origin = the file's path); returns
// what was loaded, or nullopt when that file was loaded already (a no-op). Loading runs the
// library's code as the user: a file (or its folder) writable by group or others, or owned by
// another user than this one or root, is refused before it is opened (docs/writing-a-plugin.md).
// When the plugin has a manifest that describes it (plugin_manifest.hpp), its components are
// registered from the manifest and the library is opened only when one of them is first made.
std::optional<LoadedPlugin> load_plugin(const std::filesystem::path& file, Registry& registry);

// The same, always opening the library now, whether or not it has a manifest.
std::optional<LoadedPlugin> load_plugin_library(const std::filesystem::path& file,
                                                Registry& registry);

// The plugin files of a directory: every lib*.so in it, sorted by name.
std::vector<std::filesystem::path> plugin_files_in(const std::filesystem::path& directory);

// The directories of STARLING_PLUGIN_PATH (colon-separated; empty entries ignored).
std::vector<std::filesystem::path> plugin_path_from_environment();

// The plugins a YAML file (an experiment or a scenario) lists under its top-level `plugins:`
// key, resolved against the file's folder. A file without the key lists none.
std::vector<std::filesystem::path> plugins_listed_in(const std::filesystem::path& yaml_file);

// Where the built-in plugins live relative to the running executable:
// <exe dir>/../lib/starling/plugins (the same layout in the build tree and an install prefix).
std::filesystem::path builtin_plugin_directory();

}  // namespace starling
