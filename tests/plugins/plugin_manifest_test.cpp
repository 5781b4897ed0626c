// A plugin with a manifest (plugin_manifest.hpp) is registered without being opened, opened the
// first time one of its components is made, and loaded at once when its manifest does not
// describe it.
#include "starling/core/plugin_manifest.hpp"
#include "starling/core/error.hpp"
#include "starling/core/plugin_loader.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <dlfcn.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>

using namespace starling;
namespace fs = std::filesystem;

namespace {

const fs::path lazy_fixture = fs::path(PLUGIN_FIXTURES) / "libtest_lazy_walk.so";

// The lazy walk plugin and its manifest copied into a fresh folder: a new file is a library this
// process has not opened yet, whatever the other test cases did.
struct PluginCopy {
    fs::path folder;
    fs::path library;
    fs::path manifest;

    PluginCopy() {
        std::string pattern = (fs::temp_directory_path() / "starling-manifest-XXXXXX").string();
        REQUIRE(::mkdtemp(pattern.data()) != nullptr);
        folder = pattern;
        library = folder / lazy_fixture.filename();
        manifest = manifest_path_for(library);
        fs::copy_file(lazy_fixture, library);
        fs::copy_file(manifest_path_for(lazy_fixture), manifest);
    }
    ~PluginCopy() {
        std::error_code ec;
        fs::remove_all(folder, ec);
    }
    nlohmann::json read_manifest() const {
        std::ifstream in(manifest);
        return nlohmann::json::parse(in);
    }
    void write_manifest(const std::string& text) const { std::ofstream(manifest) << text; }
};

// Whether the process has the library open, without opening it.
bool is_open(const fs::path& library) {
    void* handle = ::dlopen(library.c_str(), RTLD_NOW | RTLD_NOLOAD);
    if (handle) ::dlclose(handle);
    return handle != nullptr;
}

}  // namespace

TEST_CASE("the build writes a manifest for a plugin that asks for one, and only for it",
          "[plugins][manifest]") {
    CHECK(fs::is_regular_file(manifest_path_for(lazy_fixture)));
    CHECK_FALSE(fs::exists(manifest_path_for(fs::path(PLUGIN_FIXTURES) / "libtest_walk.so")));
    const auto manifest = PluginCopy().read_manifest();
    CHECK(manifest.at("plugin") == "test_lazy_walk");
    CHECK(manifest.at("components").at("algorithms").at(0).at("info").at("name") ==
          "test-lazy-walk");
}

TEST_CASE("a plugin with a manifest is registered unopened and opened on first use",
          "[plugins][manifest]") {
    const PluginCopy copy;
    const std::string path = fs::canonical(copy.library).string();
    Registry lazy;
    const auto loaded = load_plugin(copy.library, lazy);
    REQUIRE(loaded);
    CHECK(loaded->name == "test_lazy_walk");
    CHECK(loaded->path == path);
    CHECK_FALSE(is_open(copy.library));
    const AlgorithmEntry* entry = lazy.find_algorithm("test-lazy-walk");
    REQUIRE(entry != nullptr);
    CHECK(entry->origin == path);
    CHECK(lazy.has_plugin(path));
    // Loading it again is a no-op, as for any plugin.
    CHECK_FALSE(load_plugin(copy.library, lazy));

    // What the registry lists is what the library itself registers, parameters and all.
    Registry opened;
    const PluginCopy other;  // another file, so that this registry's load opens it
    load_plugin_library(other.library, opened);
    auto listed = to_json(lazy);
    auto listed_opened = to_json(opened);
    listed["algorithms"][0].erase("origin");
    listed_opened["algorithms"][0].erase("origin");
    listed["problems"][0].erase("origin");
    listed_opened["problems"][0].erase("origin");
    CHECK(listed == listed_opened);
    CHECK_FALSE(is_open(copy.library));

    // Making the optimizer opens the library and runs its code.
    const AnyOptimizer optimizer = entry->make(default_parameters(entry->info), lazy);
    CHECK(optimizer.name() == "test-lazy-walk");
    CHECK(is_open(copy.library));
    // The plugin's problem factory is the library's own (it throws "not used").
    CHECK_THROWS_WITH(lazy.problem("test-lazy-walk-problem").make({}, {}),
                      Catch::Contains("not used"));
}

TEST_CASE("a manifest that does not describe the library is not used: the library is opened",
          "[plugins][manifest]") {
    const auto opened_at_once = [](const PluginCopy& copy) {
        Registry registry;
        REQUIRE(load_plugin(copy.library, registry));
        CHECK(registry.find_algorithm("test-lazy-walk") != nullptr);
        return is_open(copy.library);
    };
    SECTION("the library changed since the manifest was written") {
        const PluginCopy copy;
        auto manifest = copy.read_manifest();
        manifest["library"]["fnv1a64"] = "0000000000000000";
        copy.write_manifest(manifest.dump());
        CHECK(opened_at_once(copy));
    }
    SECTION("the manifest was written by another starling") {
        const PluginCopy copy;
        auto manifest = copy.read_manifest();
        manifest["framework_version"] = "0.0.1";
        copy.write_manifest(manifest.dump());
        CHECK(opened_at_once(copy));
    }
    SECTION("the manifest is cut short") {
        const PluginCopy copy;
        copy.write_manifest(copy.read_manifest().dump().substr(0, 300));
        CHECK(opened_at_once(copy));
    }
    SECTION("an entry of the manifest is malformed") {
        const PluginCopy copy;
        auto manifest = copy.read_manifest();
        manifest["components"]["algorithms"][0]["info"]["parameters"][0]["type"] = "complex";
        copy.write_manifest(manifest.dump());
        CHECK(opened_at_once(copy));
    }
    SECTION("there is none") {
        const PluginCopy copy;
        fs::remove(copy.manifest);
        CHECK(opened_at_once(copy));
    }
}

TEST_CASE("a manifest that lists what its library does not register fails when it is opened",
          "[plugins][manifest]") {
    const PluginCopy copy;
    auto manifest = copy.read_manifest();
    manifest["components"]["algorithms"][0]["info"]["summary"] = "edited by hand";
    copy.write_manifest(manifest.dump());
    Registry registry;
    load_plugin(copy.library, registry);
    const AlgorithmEntry& entry = registry.algorithm("test-lazy-walk");
    CHECK(entry.info.summary == "edited by hand");
    CHECK_THROWS_WITH(entry.make(default_parameters(entry.info), registry),
                      Catch::Contains(copy.library.filename().string()) &&
                          Catch::Contains("no longer registers what its manifest") &&
                          Catch::Contains("manifest.json"));
}

TEST_CASE("names from a manifest collide as a loaded plugin's do", "[plugins][manifest]") {
    const PluginCopy first;
    const PluginCopy second;
    Registry registry;
    load_plugin(first.library, registry);
    const auto algorithms_before = registry.algorithms().size();
    const auto problems_before = registry.problems().size();
    try {
        load_plugin(second.library, registry);
        FAIL("the second copy's names were accepted");
    } catch (const Error& e) {
        CHECK_THAT(e.what(), Catch::Contains(second.folder.filename().string()) &&
                                 Catch::Contains("already registered") &&
                                 Catch::Contains(first.folder.filename().string()));
    }
    CHECK(registry.algorithms().size() == algorithms_before);
    CHECK(registry.problems().size() == problems_before);
    CHECK_FALSE(registry.has_plugin(fs::canonical(second.library).string()));
}

TEST_CASE("the built-in pagmo plugin's manifest lists what the library registers",
          "[plugins][manifest]") {
    const fs::path pagmo = fs::path(BUILTIN_PLUGINS) / "libstarling_pagmo.so";
    REQUIRE(fs::is_regular_file(manifest_path_for(pagmo)));
    Registry from_manifest;
    load_plugin(pagmo, from_manifest);
    Registry from_library;
    load_plugin_library(pagmo, from_library);
    CHECK(from_manifest.algorithms().size() > 10);
    CHECK(from_manifest.problems().size() == 58);  // CEC 2013 (28) and CEC 2014 (30)
    CHECK(to_json(from_manifest) == to_json(from_library));
}

TEST_CASE("a plugin that registers extension entries cannot have a manifest",
          "[plugins][manifest]") {
    const fs::path path_planning =
        fs::path(BUILTIN_PLUGINS) / "libstarling_path_planning_plugin.so";
    CHECK_FALSE(fs::exists(manifest_path_for(path_planning)));
    CHECK_THROWS_WITH(make_plugin_manifest(path_planning),
                      Catch::Contains("libstarling_path_planning_plugin.so") &&
                          Catch::Contains("cost-term entries"));
}
