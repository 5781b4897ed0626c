#pragma once
// A plugin's manifest: the list of what a plugin registers (names, summaries, parameters, the
// defaults of its algorithms), written next to the library at build time as
// lib<name>.manifest.json. With it, `starling` lists, validates and checks a plugin's
// components without opening the library, and opens it only when one of them is first made:
// a plugin that is not used costs no memory (the pagmo plugin, with libpagmo, is a third of the
// resident memory of a `starling plan` that never calls it).
//
// The manifest is a cache of the library, never a second source of truth: it records the
// library's size and a hash of its bytes, and the plugin ABI, framework version and compiler
// stamp it was written with; when any of them differs from the library on disk or from this
// starling, the library is loaded at once, as without a manifest. A plugin that registers an
// extension entry (the path planner's cost terms) cannot have one: the registry hands out an
// extension's value directly, so nothing can stand in for it until the library is open.

#include "starling/core/plugin_loader.hpp"
#include "starling/core/registry.hpp"

#include <nlohmann/json_fwd.hpp>

#include <filesystem>
#include <optional>

namespace starling {

// lib<name>.so -> lib<name>.manifest.json in the same folder.
std::filesystem::path manifest_path_for(const std::filesystem::path& library);

// The manifest of the plugin library `library`: loads it (into a registry of its own) and
// describes every entry it registers. Throws starling::Error when the plugin cannot be loaded
// or registers something a manifest cannot describe (an extension entry).
nlohmann::json make_plugin_manifest(const std::filesystem::path& library);

// When the manifest next to `library` (canonical path) describes it, registers the components
// it lists into `registry` (origin = the library's path) and returns what was registered; the
// library itself is loaded the first time one of them is made, and its own entries are used
// from then on. nullopt, with the registry untouched, when there is no manifest or it does not
// describe this library and this starling: the caller loads the library instead.
std::optional<LoadedPlugin> register_from_manifest(const std::string& library, Registry& registry);

}  // namespace starling
