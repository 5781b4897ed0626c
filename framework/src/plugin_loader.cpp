#include "starling/plugin_loader.hpp"

#include "starling/error.hpp"
#include "starling/plugin.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>

namespace starling {

namespace {

using DescriptorFunction = const PluginDescriptor* (*)();

// dlopen and the registration of one plugin happen one at a time.
std::mutex& loader_mutex() {
    static std::mutex m;
    return m;
}

}  // namespace

void load_plugin(const std::filesystem::path& file, Registry& registry) {
    std::error_code ec;
    const auto canonical = std::filesystem::weakly_canonical(file, ec);
    const std::string path = (ec ? file : canonical).string();
    std::lock_guard lock(loader_mutex());
    if (registry.has_plugin(path)) return;
    if (!std::filesystem::exists(path)) throw Error(fmt::format("plugin {}: file not found", path));

    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* why = dlerror();
        throw Error(fmt::format("plugin {}: cannot be loaded as a shared library: {}", path,
                                why ? why : "unknown reason"));
    }
    auto entry = reinterpret_cast<DescriptorFunction>(dlsym(handle, "starling_plugin_descriptor"));
    if (!entry) {
        dlclose(handle);
        throw Error(fmt::format(
            "plugin {}: not a starling plugin (no entry point starling_plugin_descriptor; "
            "build it with starling_add_plugin() or the STARLING_PLUGIN macro)",
            path));
    }
    const PluginDescriptor* d = entry();
    // The descriptor's strings live in the library: build any message before unloading it.
    std::string refusal;
    if (!d || d->abi != STARLING_PLUGIN_ABI)
        refusal = fmt::format(
            "plugin {}: built for plugin ABI {} but this starling has ABI {} (framework {}); "
            "rebuild the plugin against this starling",
            path, d ? d->abi : 0u, STARLING_PLUGIN_ABI, STARLING_VERSION);
    else if (std::string(d->build_tag) != STARLING_PLUGIN_BUILD_TAG)
        refusal = fmt::format("plugin {}: built with C++ ABI '{}' but starling uses '{}'", path,
                              d->build_tag, STARLING_PLUGIN_BUILD_TAG);
    else if (std::string(d->framework_version) != STARLING_VERSION)
        refusal = fmt::format("plugin {}: built against starling {} but this is starling {}", path,
                              d->framework_version, STARLING_VERSION);
    if (!refusal.empty()) {
        dlclose(handle);
        throw Error(refusal);
    }

    // Register into a copy first, so a collision half-way leaves the registry untouched.
    Registry trial = registry;
    const std::string previous_origin = registry.origin();
    trial.set_origin(path);
    try {
        d->register_components(trial);
    } catch (const std::exception& e) {
        // Keep the library loaded: the trial registry's entries may point into it and are
        // being destroyed now; unloading first could run their destructors from freed code.
        throw Error(fmt::format("plugin {}: {}", path, e.what()));
    }
    trial.set_origin(previous_origin);
    trial.add_plugin(path);
    // Loaded libraries stay loaded (no dlclose): the registry holds functions that live in them.
    registry = std::move(trial);
}

std::vector<std::filesystem::path> plugin_files_in(const std::filesystem::path& directory) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    if (!std::filesystem::is_directory(directory, ec)) return files;
    for (const auto& entry : std::filesystem::directory_iterator(directory, ec)) {
        const auto name = entry.path().filename().string();
        if (entry.is_regular_file() && name.starts_with("lib") && name.ends_with(".so"))
            files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::vector<std::filesystem::path> plugin_path_from_environment() {
    std::vector<std::filesystem::path> dirs;
    const char* value = std::getenv("STARLING_PLUGIN_PATH");
    if (!value) return dirs;
    std::string text = value;
    std::size_t start = 0;
    while (start <= text.size()) {
        const auto colon = text.find(':', start);
        const std::string part =
            text.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
        if (!part.empty()) dirs.emplace_back(part);
        if (colon == std::string::npos) break;
        start = colon + 1;
    }
    return dirs;
}

std::vector<std::filesystem::path> plugins_listed_in(const std::filesystem::path& yaml_file) {
    std::vector<std::filesystem::path> plugins;
    YAML::Node root;
    try {
        root = YAML::LoadFile(yaml_file.string());
    } catch (const YAML::Exception&) {
        return plugins;  // the command reading the file reports its errors properly
    }
    if (!root.IsMap() || !root["plugins"]) return plugins;
    const ConfigLocation where{yaml_file.string(), "plugins"};
    const YAML::Node list = root["plugins"];
    if (!list.IsSequence()) throw ConfigError(where, "expected a list of plugin library paths");
    for (std::size_t i = 0; i < list.size(); ++i) {
        if (!list[i].IsScalar()) throw ConfigError(where.index(i), "expected a path");
        std::filesystem::path p = list[i].Scalar();
        plugins.push_back((p.is_absolute() ? p : yaml_file.parent_path() / p).lexically_normal());
    }
    return plugins;
}

std::filesystem::path builtin_plugin_directory() {
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) return {};
    return (exe.parent_path() / ".." / "lib" / "starling" / "plugins").lexically_normal();
}

}  // namespace starling
