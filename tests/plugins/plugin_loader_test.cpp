#include "starling/core/plugin_loader.hpp"

#include "starling/version_config.hpp"

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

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

namespace {

// A copy of the walk plugin in a folder of its own, with the given modes.
std::filesystem::path plugin_copy(const std::filesystem::path& folder, std::filesystem::perms file,
                                  std::filesystem::perms dir) {
    namespace fs = std::filesystem;
    fs::remove_all(folder);
    fs::create_directories(folder);
    const auto copy = folder / "libcopied_walk.so";
    fs::copy_file(fixture("libtest_walk.so"), copy);
    fs::permissions(copy, file);
    fs::permissions(folder, dir);
    return copy;
}

}  // namespace

TEST_CASE("a plugin file or folder others could have written is refused, as ssh refuses a key",
          "[plugins]") {
    namespace fs = std::filesystem;
    using fs::perms;
    const fs::path base = fs::temp_directory_path() / fmt::format("starling-perms-{}", getpid());
    const perms owner_rwx = perms::owner_all;
    const perms usual = owner_rwx | perms::group_read | perms::group_exec | perms::others_read |
                        perms::others_exec;  // 0755
    SECTION("file writable by its group") {
        Registry registry;
        const auto file = plugin_copy(base / "a", usual | perms::group_write, usual);
        CHECK_THAT(load_error(file, registry),
                   Catch::Contains("libcopied_walk.so") && Catch::Contains("refused") &&
                       Catch::Contains("writable by its group") && Catch::Contains("0775") &&
                       Catch::Contains("chmod go-w"));
        CHECK(registry.algorithms().empty());
    }
    SECTION("file writable by others") {
        Registry registry;
        const auto file = plugin_copy(base / "b", usual | perms::others_write, usual);
        CHECK_THAT(load_error(file, registry), Catch::Contains("writable by others"));
    }
    SECTION("folder writable by others") {
        Registry registry;
        const auto file =
            plugin_copy(base / "c", usual, usual | perms::group_write | perms::others_write);
        CHECK_THAT(load_error(file, registry),
                   Catch::Contains("libcopied_walk.so") && Catch::Contains("its folder") &&
                       Catch::Contains("0777") && Catch::Contains("replace the plugin"));
    }
    SECTION("a sticky shared folder (like /tmp) with the user's own file, and a tidy folder") {
        Registry registry;
        const auto file = plugin_copy(base / "d", usual, perms::all | perms::sticky_bit);
        const auto loaded = load_plugin(file, registry);
        REQUIRE(loaded);
        CHECK(loaded->name == "test_walk");
        CHECK_THAT(loaded->path, Catch::Contains("libcopied_walk.so"));
        CHECK(loaded->framework_version == STARLING_VERSION);
        CHECK_FALSE(load_plugin(file, registry));  // already loaded: nothing new
        Registry other;
        CHECK(load_plugin(plugin_copy(base / "e", usual, usual), other));
    }
    fs::remove_all(base);
}

TEST_CASE("plugins named on the command line are announced on stderr, not stdout", "[plugins]") {
    const std::string out =
        (std::filesystem::temp_directory_path() / fmt::format("starling-announce-{}", getpid()))
            .string();
    const std::string command =
        fmt::format("{} --plugin {} list > {}.out 2> {}.err", STARLING_EXECUTABLE,
                    fixture("libtest_walk.so").string(), out, out);
    REQUIRE(std::system(command.c_str()) == 0);
    const auto read = [](const std::string& file) {
        std::ifstream in(file);
        return std::string((std::istreambuf_iterator<char>(in)), {});
    };
    const std::string said = read(out + ".err");
    CHECK_THAT(
        said, Catch::Contains("loaded plugin 'test_walk'") &&
                  Catch::Contains(std::filesystem::canonical(fixture("libtest_walk.so")).string()));
    const std::string listed = read(out + ".out");
    CHECK_THAT(listed, Catch::Contains("test-walk"));
    CHECK_THAT(listed, !Catch::Contains("loaded plugin"));
    // Built-in plugins are part of the installation and are not announced.
    CHECK(std::count(said.begin(), said.end(), '\n') == 1);
    std::filesystem::remove(out + ".out");
    std::filesystem::remove(out + ".err");
}
