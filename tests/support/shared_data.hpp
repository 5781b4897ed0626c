#pragma once
// Access to ../shared (the paper's DEM and reference vectors) for tests.
//
// A test that needs a shared file calls require_shared_file(): when the file is absent the test
// is skipped with a clear message, except under CI=true, where absence is a failure.

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace starling::testing {

inline std::filesystem::path shared_dir() {
    if (const char* env = std::getenv("STARLING_SHARED_DIR"); env && *env) return env;
    return STARLING_SHARED_DIR;
}

inline bool running_in_ci() {
    const char* ci = std::getenv("CI");
    return ci && std::string(ci) == "true";
}

// Returns the path of a file under shared/, or an empty path when the test must be skipped
// (the caller then returns). Under CI=true a missing file fails the test.
inline std::filesystem::path require_shared_file(const std::string& relative) {
    const auto path = shared_dir() / relative;
    if (std::filesystem::exists(path)) return path;
    if (running_in_ci()) FAIL("shared data missing under CI=true: " << path.string());
    WARN("SKIPPED: shared data not found: " << path.string()
                                            << " (set STARLING_SHARED_DIR to the shared folder)");
    return {};
}

}  // namespace starling::testing
