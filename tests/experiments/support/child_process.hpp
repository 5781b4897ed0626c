#pragma once
// The real executable as a child process, for tests that kill, interrupt or starve it.

#include "experiment_fixtures.hpp"

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

namespace starling::testing {

// Starts `starling ARGS...` with its output discarded, or its standard error written to
// `stderr_file`; returns its pid.
inline pid_t spawn_starling(const std::vector<std::string>& args,
                            const std::string& stderr_file = "/dev/null") {
    std::vector<std::string> argv_text{STARLING_EXECUTABLE};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_text)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, STARLING_EXECUTABLE, &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    REQUIRE(rc == 0);
    return pid;
}

inline int wait_for(pid_t pid) {
    int status = 0;
    REQUIRE(waitpid(pid, &status, 0) == pid);
    return status;
}

inline std::size_t lines_in(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return 0;
    const std::string text = read_text(file);
    return std::size_t(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace starling::testing
