#pragma once
// What the shard, merge and MPI tests share: running a command and capturing its output, and the
// results files with their timing fields blanked, so that two result directories can be
// compared byte for byte apart from when and how fast they were written.

#include <array>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace starling::testing {

struct CommandOutput {
    int status = -1;   // the exit code; -1 when killed by a signal
    std::string text;  // standard output and standard error together
};

// Runs `command` through the shell, stdout and stderr captured together.
inline CommandOutput run_command(const std::string& command) {
    CommandOutput out;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return out;
    std::array<char, 4096> buffer{};
    std::size_t n;
    while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
        out.text.append(buffer.data(), n);
    const int status = pclose(pipe);
    out.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return out;
}

// A word for the shell, single-quoted.
inline std::string quoted(const std::string& word) {
    std::string q = "'";
    for (char c : word)
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// `starling ARGS...` (the executable under test).
inline CommandOutput run_starling(const std::vector<std::string>& args) {
    std::string command = quoted(STARLING_EXECUTABLE);
    for (const auto& a : args) {
        command += ' ';
        command += quoted(a);
    }
    return run_command(command);
}

// runs.jsonl with every "wall_seconds" value replaced by 0: the rest must be the same bytes.
inline std::string jsonl_without_timing(const std::string& text) {
    static const std::regex wall(R"("wall_seconds":[^,}]*)");
    return std::regex_replace(text, wall, R"("wall_seconds":0)");
}

// manifest.json with its "started" and "finished" values blanked.
inline std::string manifest_without_timing(const std::string& text) {
    static const std::regex times(R"re("(started|finished)": (null|"[^"]*"))re");
    return std::regex_replace(text, times, R"("$1": "")");
}

}  // namespace starling::testing
