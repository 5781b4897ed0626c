#include "starling/core/plugin_loader.hpp"

#include "starling/core/error.hpp"
#include "starling/core/plugin.hpp"
#include "starling/core/plugin_manifest.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <dlfcn.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <mutex>

namespace starling {

namespace {

using DescriptorFunction = const PluginDescriptor* (*)();

// dlopen and the registration of one plugin happen one at a time.
std::mutex& loader_mutex() {
    static std::mutex m;
    return m;
}

std::string octal_mode(mode_t mode) {
    return fmt::format("{:04o}", unsigned(mode & 07777));
}

// Loading a plugin runs its code with the user's rights, so, as ssh does with a private key,
// a file or folder that someone else could have written is refused: writable by group or
// others (a folder with the sticky bit, like /tmp, only when the file is the user's own), or
// owned by another user than this one or root.
void check_who_can_write(const std::string& path) {
    struct stat file {};
    if (::stat(path.c_str(), &file) != 0)
        throw Error(fmt::format("plugin {}: cannot be read: {}", path, std::strerror(errno)));
    const uid_t me = ::geteuid();
    if (file.st_uid != me && file.st_uid != 0)
        throw Error(
            fmt::format("plugin {}: refused: it belongs to another user (uid {}), who "
                        "chooses the code it runs; loading a plugin runs its code as you",
                        path, file.st_uid));
    if (file.st_mode & (S_IWGRP | S_IWOTH))
        throw Error(fmt::format(
            "plugin {}: refused: the file is writable by {} (mode {}), so "
            "anyone in it chooses the code starling runs as you; make it "
            "yours alone: chmod go-w {}",
            path, file.st_mode & S_IWOTH ? "others" : "its group", octal_mode(file.st_mode), path));
    const std::string folder = std::filesystem::path(path).parent_path().string();
    struct stat dir {};
    if (::stat(folder.c_str(), &dir) != 0)
        throw Error(
            fmt::format("plugin {}: its folder cannot be read: {}", path, std::strerror(errno)));
    const bool sticky = dir.st_mode & S_ISVTX;
    if ((dir.st_mode & (S_IWGRP | S_IWOTH)) && !(sticky && file.st_uid == me))
        throw Error(
            fmt::format("plugin {}: refused: its folder {} is writable by {} (mode {}), "
                        "so anyone in it can replace the plugin; chmod go-w {} or move "
                        "the plugin to a folder of your own",
                        path, folder, dir.st_mode & S_IWOTH ? "others" : "its group",
                        octal_mode(dir.st_mode), folder));
    if (dir.st_uid != me && dir.st_uid != 0)
        throw Error(
            fmt::format("plugin {}: refused: its folder {} belongs to another user (uid "
                        "{})",
                        path, folder, dir.st_uid));
}

enum class Manifest : bool { ignored, used };

std::optional<LoadedPlugin> load(const std::filesystem::path& file, Registry& registry,
                                 Manifest manifest) {
    std::error_code ec;
    const auto canonical = std::filesystem::weakly_canonical(file, ec);
    const std::string path = (ec ? file : canonical).string();
    std::lock_guard lock(loader_mutex());
    if (registry.has_plugin(path)) return std::nullopt;
    if (!std::filesystem::exists(path)) throw Error(fmt::format("plugin {}: file not found", path));
    check_who_can_write(path);
    if (manifest == Manifest::used)
        if (auto registered = register_from_manifest(path, registry)) return registered;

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

    // On a failure the library stays loaded: the discarded copy's entries may point into it
    // and are destroyed on the way out; unloading first could run their destructors from freed
    // code. Loaded libraries stay loaded anyway (no dlclose): the registry holds their functions.
    registry.add_plugin(path, d->register_components);
    return LoadedPlugin{path, d->name ? d->name : "", d->framework_version};
}

}  // namespace

std::optional<LoadedPlugin> load_plugin(const std::filesystem::path& file, Registry& registry) {
    return load(file, registry, Manifest::used);
}

std::optional<LoadedPlugin> load_plugin_library(const std::filesystem::path& file,
                                                Registry& registry) {
    return load(file, registry, Manifest::ignored);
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
