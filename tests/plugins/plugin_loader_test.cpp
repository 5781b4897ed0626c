#include "starling/plugin_loader.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

using namespace starling;

namespace {
std::filesystem::path fixture(const std::string& name) {
    return std::filesystem::path(PLUGIN_FIXTURES) / name;
}
std::string load_error(const std::filesystem::path& file, Registry& registry) {
    try {
        load_plugin(file, registry);
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}
}  // namespace

TEST_CASE("a plugin's components appear in the registry with the plugin as origin", "[plugins]") {
    Registry registry;
    load_plugin(fixture("libtest_walk.so"), registry);
    const AlgorithmEntry* entry = registry.find_algorithm("test-walk");
    REQUIRE(entry != nullptr);
    CHECK_THAT(entry->origin, Catch::Contains("libtest_walk.so"));
    CHECK(registry.origin() == "built-in");
    // The optimizer made by the plugin's factory really runs.
    const AnyOptimizer optimizer = entry->make({}, registry);
    CHECK(optimizer.name() == "test-walk");
    // Loading the same file again is a no-op, not a collision.
    CHECK_NOTHROW(load_plugin(fixture("libtest_walk.so"), registry));
}

TEST_CASE("a name collision names both files and leaves the registry unchanged", "[plugins]") {
    Registry registry;
    load_plugin(fixture("libtest_walk.so"), registry);
    const auto problems_before = registry.problems().size();
    const std::string message = load_error(fixture("libtest_walk_again.so"), registry);
    CHECK_THAT(message, Catch::Contains("libtest_walk_again.so") &&
                            Catch::Contains("already registered") &&
                            Catch::Contains("libtest_walk.so"));
    CHECK(registry.problems().size() == problems_before);
}

TEST_CASE("libraries that are not plugins for this starling are refused clearly", "[plugins]") {
    Registry registry;
    CHECK_THAT(load_error(fixture("libtest_wrong_abi.so"), registry),
               Catch::Contains("libtest_wrong_abi.so") && Catch::Contains("ABI 999"));
    CHECK_THAT(load_error(fixture("libtest_no_entry.so"), registry),
               Catch::Contains("libtest_no_entry.so") && Catch::Contains("no entry point"));
    CHECK_THAT(load_error(fixture("libnot_a_library.so"), registry),
               Catch::Contains("libnot_a_library.so") && Catch::Contains("cannot be loaded"));
    CHECK_THAT(load_error(fixture("libmissing.so"), registry),
               Catch::Contains("libmissing.so") && Catch::Contains("not found"));
    CHECK(registry.algorithms().empty());
}

TEST_CASE("plugin directories and STARLING_PLUGIN_PATH are read as documented", "[plugins]") {
    const auto files = plugin_files_in(PLUGIN_FIXTURES);
    CHECK(std::find(files.begin(), files.end(), fixture("libtest_walk.so")) != files.end());
    CHECK(std::is_sorted(files.begin(), files.end()));
    ::setenv("STARLING_PLUGIN_PATH", "/a::/b/c:", 1);
    const auto dirs = plugin_path_from_environment();
    ::unsetenv("STARLING_PLUGIN_PATH");
    REQUIRE(dirs.size() == 2);
    CHECK(dirs[0] == "/a");
    CHECK(dirs[1] == "/b/c");
}
