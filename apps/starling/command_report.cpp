// `starling report DIR [--out REPORT_DIR]`: runs the Python report generator (tools/report/,
// docs/report.md) with Debian's /usr/bin/python3, passes the arguments through and returns its
// exit status. The generator is looked for in $STARLING_REPORT_DIR, then next to an installed
// executable (<exe dir>/../share/starling/report), then in the source tree it was built from.

#include "commands.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

extern char** environ;

namespace starling::cli {

namespace {

namespace fs = std::filesystem;

constexpr const char* default_python = "/usr/bin/python3";

bool holds_report_tool(const fs::path& dir) {
    std::error_code ec;
    return fs::is_regular_file(dir / "__main__.py", ec) &&
           fs::is_directory(dir / "starling_report", ec);
}

fs::path own_executable() {
    std::error_code ec;
    fs::path path = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path{} : path;
}

// The report tool's folder, or nullopt after printing where it was looked for.
std::optional<fs::path> locate_report_tool() {
    if (const char* env = std::getenv("STARLING_REPORT_DIR"); env && *env) {
        // An explicit choice is never silently replaced by another copy.
        if (holds_report_tool(env)) return fs::path(env);
        std::cerr << "starling report: STARLING_REPORT_DIR=" << env
                  << " does not hold the report generator (no __main__.py and starling_report/ "
                     "there)\n";
        return std::nullopt;
    }
    std::vector<fs::path> tried;
    if (const fs::path exe = own_executable(); !exe.empty()) {
        const fs::path installed =
            exe.parent_path().parent_path() / "share" / "starling" / "report";
        if (holds_report_tool(installed)) return installed;
        tried.push_back(installed);
    }
    const fs::path source = STARLING_REPORT_SOURCE_DIR;
    if (holds_report_tool(source)) return source;
    tried.push_back(source);
    std::cerr
        << "starling report: the report generator (tools/report/) was not found; looked in:\n";
    for (const auto& path : tried)
        std::cerr << "  " << path.string() << "\n";
    std::cerr << "Set STARLING_REPORT_DIR to the tools/report folder of a starling source tree.\n";
    return std::nullopt;
}

std::string python_interpreter() {
    // STARLING_PYTHON is for systems where Debian's python3 lives elsewhere (and for tests).
    if (const char* env = std::getenv("STARLING_PYTHON"); env && *env) return env;
    return default_python;
}

}  // namespace

int command_report(const std::vector<std::string>& args, const Registry& registry) {
    (void)registry;
    const auto tool = locate_report_tool();
    if (!tool) return 1;
    const std::string python = python_interpreter();
    if (::access(python.c_str(), X_OK) != 0) {
        std::cerr << "starling report: " << python << " not found or not executable: the report "
                  << "needs Debian's python3 with matplotlib, numpy and scipy\n"
                  << "  (sudo apt-get install python3 python3-matplotlib python3-numpy "
                     "python3-scipy, or tools/install-deps.sh)\n";
        return 1;
    }
    // The report asks `starling stats` for its tables through this variable.
    if (const fs::path exe = own_executable(); !exe.empty())
        ::setenv("STARLING_EXECUTABLE", exe.c_str(), 1);

    // -B: no __pycache__ in the source tree or the install prefix.
    std::vector<std::string> argv_strings = {python, "-B", tool->string()};
    argv_strings.insert(argv_strings.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& s : argv_strings)
        argv.push_back(s.data());
    argv.push_back(nullptr);

    std::cout.flush();
    std::cerr.flush();
    pid_t child = 0;
    if (const int error =
            ::posix_spawn(&child, python.c_str(), nullptr, nullptr, argv.data(), environ);
        error != 0) {
        std::cerr << "starling report: cannot start " << python << ": " << std::strerror(error)
                  << "\n";
        return 1;
    }
    int status = 0;
    while (::waitpid(child, &status, 0) < 0) {
        if (errno != EINTR) {
            std::cerr << "starling report: waiting for " << python << ": " << std::strerror(errno)
                      << "\n";
            return 1;
        }
    }
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    if (WIFSIGNALED(status)) {
        std::cerr << "starling report: the report generator was killed by signal "
                  << WTERMSIG(status) << "\n";
        return 128 + WTERMSIG(status);
    }
    return 1;
}

}  // namespace starling::cli
