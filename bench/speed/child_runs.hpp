#pragma once
// The parts of speed_ratios that run programs as child processes: this build's `starling`, 0.1.0's
// (built by tools/bench-vs-0.1.0.sh in ../old-0.1.0), GNU time.

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace starling::bench {

struct ChildRun {
    int exit_code = -1;        // -1 when the child did not exit normally
    double cpu_seconds = 0.0;  // user + system, the child's own (wait4)
    double wall_seconds = 0.0;
};

// Runs words[0] with arguments words[1...], its standard output written to `stdout_file`
// (discarded by default); nothing when it could not be started.
inline std::optional<ChildRun> run_child(std::vector<std::string> words,
                                         const std::string& stdout_file = "/dev/null") {
    std::vector<char*> argv;
    for (auto& w : words)
        argv.push_back(w.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    const auto start = std::chrono::steady_clock::now();
    pid_t child = 0;
    const int spawned = posix_spawn(&child, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) return std::nullopt;
    int status = 0;
    rusage usage{};
    if (wait4(child, &status, 0, &usage) != child) return std::nullopt;
    ChildRun run;
    run.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    run.cpu_seconds = double(usage.ru_utime.tv_sec) + 1e-6 * double(usage.ru_utime.tv_usec) +
                      double(usage.ru_stime.tv_sec) + 1e-6 * double(usage.ru_stime.tv_usec);
    if (WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
    return run;
}

// Peak resident memory (MB) and wall time of a child, measured by GNU time (Debian's `time`).
// Not the child's rusage as this process sees it: Linux counts into a child's peak the memory of
// the process it was spawned from (this one, with a benchmark's DEM and libpagmo), while GNU
// time is a small process of its own.
struct ChildPeak {
    double megabytes = 0.0;
    double seconds = 0.0;
    int exit_code = -1;
};
inline std::optional<ChildPeak> peak_of(const std::vector<std::string>& words,
                                        const std::string& measurement_file) {
    std::vector<std::string> timed{"/usr/bin/time", "-f", "%M %e", "-o", measurement_file};
    timed.insert(timed.end(), words.begin(), words.end());
    const auto run = run_child(timed);
    if (!run || run->exit_code < 0) return std::nullopt;
    // With a non-zero exit GNU time writes "Command exited with non-zero status N" first.
    std::ifstream in(measurement_file);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    if (text.size() < 2) return std::nullopt;
    std::istringstream last(text.substr(text.find_last_of('\n', text.size() - 2) + 1));
    double kibibytes = 0.0, seconds = 0.0;
    if (!(last >> kibibytes >> seconds)) return std::nullopt;
    return ChildPeak{kibibytes * 1024.0 / 1e6, seconds, run->exit_code};
}

}  // namespace starling::bench
