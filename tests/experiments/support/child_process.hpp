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

// Starts the program words[0] with arguments words[1...], its standard output to `stdout_file`
// and its standard error to `stderr_file` (the same path: both into one file); returns its pid.
inline pid_t spawn_process(std::vector<std::string> words, const std::string& stdout_file,
                           const std::string& stderr_file) {
    std::vector<char*> argv;
    for (auto& w : words)
        argv.push_back(w.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    const int flags = O_WRONLY | O_CREAT | O_TRUNC;
    posix_spawn_file_actions_addopen(&actions, 1, stdout_file.c_str(), flags, 0644);
    if (stderr_file == stdout_file)
        posix_spawn_file_actions_adddup2(&actions, 1, 2);
    else
        posix_spawn_file_actions_addopen(&actions, 2, stderr_file.c_str(), flags, 0644);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, words[0].c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    REQUIRE(rc == 0);
    return pid;
}

// Starts `starling ARGS...` with its output discarded, or its standard error written to
// `stderr_file`; returns its pid.
inline pid_t spawn_starling(const std::vector<std::string>& args,
                            const std::string& stderr_file = "/dev/null") {
    std::vector<std::string> words{STARLING_EXECUTABLE};
    words.insert(words.end(), args.begin(), args.end());
    return spawn_process(std::move(words), "/dev/null", stderr_file);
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
