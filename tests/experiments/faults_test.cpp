// Faults during a run, on the real executable: SIGKILL at 20 random points with a resume after
// each, Ctrl-C (SIGINT) and SIGTERM, and a full disk (a small tmpfs, when run as root). Each
// must end, after --resume, with the results of an uninterrupted run, apart from timing.

#include "child_process.hpp"

#include "starling/experiment/results.hpp"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/mount.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <thread>

using namespace starling;
using nlohmann::json;
using starling::testing::csv_without_wall_time;
using starling::testing::lines_in;
using starling::testing::read_text;
using starling::testing::spawn_starling;
using starling::testing::wait_for;

namespace {

// 2 problems x 2 algorithms x 40 runs of a few milliseconds each.
const char* const experiment = R"(
name: fault-test
seed: 9
runs: 40
termination: {iterations: 400}
problems:
  - {name: sphere, label: sphere-6, dimension: 6}
  - {name: rastrigin, label: rastrigin-6, dimension: 6}
algorithms:
  - {name: pso, population: 12}
  - {name: de, population: 12}
)";
constexpr std::size_t total_runs = 160;

std::map<std::uint64_t, json> records_by_index(const std::filesystem::path& dir) {
    std::map<std::uint64_t, json> out;
    results::JsonlContents contents = results::read_jsonl(dir / "runs.jsonl");
    for (json& r : contents.records) {
        r.erase("wall_seconds");
        const auto index = r.at("index").get<std::uint64_t>();
        out[index] = std::move(r);
    }
    return out;
}

struct Setup {
    testing::TemporaryDirectory tmp;
    std::filesystem::path file = tmp / "fault-test.yaml";
    std::filesystem::path reference = tmp / "reference";
    Setup() {
        testing::write_text(file, experiment);
        const int done = wait_for(spawn_starling(
            {"run", file.string(), "--out", reference.string(), "--threads", "2", "--quiet"}));
        REQUIRE(WIFEXITED(done));
        REQUIRE(WEXITSTATUS(done) == 0);
        REQUIRE(lines_in(reference / "runs.jsonl") == total_runs);
    }
    std::vector<std::string> run_args(const std::filesystem::path& out, bool resume) const {
        std::vector<std::string> a{"run",       file.string(), "--out",  out.string(),
                                   "--threads", "2",           "--quiet"};
        if (resume) a.push_back("--resume");
        return a;
    }
    // Resumes `out` to the end and checks it against the uninterrupted run.
    void finish_and_compare(const std::filesystem::path& out) const {
        const int resumed = wait_for(spawn_starling(run_args(out, true)));
        REQUIRE(WIFEXITED(resumed));
        REQUIRE(WEXITSTATUS(resumed) == 0);
        CHECK(lines_in(out / "runs.jsonl") == total_runs);
        CHECK(records_by_index(out) == records_by_index(reference));
        CHECK(csv_without_wall_time(read_text(out / "runs.csv")) ==
              csv_without_wall_time(read_text(reference / "runs.csv")));
        CHECK(results::read_json_file(out / "manifest.json")["finished"].is_string());
    }
};

}  // namespace

TEST_CASE("SIGKILL at 20 random points, resumed each time, ends with the uninterrupted results",
          "[experiments][faults]") {
    const Setup s;
    const auto out = s.tmp / "killed";
    std::mt19937 random(20261215);
    std::size_t kills = 0, attempts = 0, finished = 0;
    bool complete = false;
    while (kills < 20 && attempts < 80 && !complete) {
        ++attempts;
        const std::size_t before = lines_in(out / "runs.jsonl");
        const pid_t child = spawn_starling(s.run_args(out, std::filesystem::exists(out)));
        // A kill point: after 0 or 1 more finished run, then 0 to 10 ms more; 0 runs means any
        // time from start-up on (reading the directory, the first run).
        const std::size_t more = std::uniform_int_distribution<std::size_t>(0, 1)(random);
        const auto delay =
            std::chrono::microseconds(std::uniform_int_distribution<int>(0, 10000)(random));
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        int status = 0;
        bool exited = false;
        while (lines_in(out / "runs.jsonl") < before + more &&
               std::chrono::steady_clock::now() < deadline) {
            if (waitpid(child, &status, WNOHANG) == child) {
                exited = true;
                break;
            }
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        if (!exited) {
            std::this_thread::sleep_for(delay);
            kill(child, SIGKILL);
            status = wait_for(child);
        }
        if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) ++kills;
        if (WIFEXITED(status)) {
            REQUIRE(WEXITSTATUS(status) == 0);
            complete = true;
        }
        // Whatever the kill point, the file reads (a torn last line at worst) and no finished
        // run was lost.
        if (std::filesystem::exists(out / "runs.jsonl")) {
            const std::size_t now = results::read_jsonl(out / "runs.jsonl").records.size();
            CHECK(now >= finished);
            finished = now;
        }
    }
    INFO("kills " << kills << " in " << attempts << " starts; runs finished " << finished);
    CHECK(kills == 20);
    CHECK(finished < total_runs);  // the kills really fell inside the experiment
    s.finish_and_compare(out);
}

TEST_CASE("SIGINT and SIGTERM finish the line being written, say how to resume, exit 128+signal",
          "[experiments][faults]") {
    const Setup s;
    for (const int signal : {SIGINT, SIGTERM}) {
        const std::string name = signal == SIGINT ? "SIGINT" : "SIGTERM";
        INFO(name);
        const auto out = s.tmp / name;
        const auto log = s.tmp / (name + ".log");
        const pid_t child = spawn_starling(s.run_args(out, false), log.string());
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
        while (lines_in(out / "runs.jsonl") < 3 && std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        REQUIRE(kill(child, signal) == 0);
        const int status = wait_for(child);
        REQUIRE(WIFEXITED(status));
        CHECK(WEXITSTATUS(status) == 128 + signal);
        const std::string said = read_text(log);
        CHECK_THAT(said, Catch::Contains("stopped by " + name) && Catch::Contains("--resume") &&
                             Catch::Contains(out.string()));
        const std::string text = read_text(out / "runs.jsonl");
        REQUIRE_FALSE(text.empty());
        CHECK(text.back() == '\n');  // the line being written was finished
        const auto contents = results::read_jsonl(out / "runs.jsonl");
        CHECK_FALSE(contents.torn_tail);
        CHECK(contents.records.size() < total_runs);
        CHECK(results::read_json_file(out / "manifest.json")["finished"].is_null());
        s.finish_and_compare(out);
    }
}

TEST_CASE("a full disk is a clear error that loses no finished run, and --resume completes later",
          "[experiments][faults]") {
    if (geteuid() != 0) {
        WARN("SKIPPED: the full-disk test mounts a small tmpfs, which needs root");
        return;
    }
    const Setup s;
    const auto mount_point = s.tmp / "small-disk";
    std::filesystem::create_directories(mount_point);
    // Room for the manifest, the problem files and a few runs' lines, not for 80.
    const std::uintmax_t line = std::filesystem::file_size(s.reference / "runs.jsonl") / total_runs;
    const std::uintmax_t bytes = 4 * 4096 + 6 * line;
    const std::string size = "size=" + std::to_string((bytes / 4096 + 1) * 4096);
    if (mount("tmpfs", mount_point.c_str(), "tmpfs", 0, size.c_str()) != 0) {
        WARN("SKIPPED: cannot mount a tmpfs here (" << std::strerror(errno) << ")");
        return;
    }
    struct Unmount {
        std::filesystem::path at;
        ~Unmount() { umount2(at.c_str(), MNT_DETACH); }
    } unmount{mount_point};
    const auto out = mount_point / "out";
    const auto log = s.tmp / "disk-full.log";
    const int status = wait_for(spawn_starling(s.run_args(out, false), log.string()));
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 1);
    CHECK_THAT(read_text(log), Catch::Contains("No space left on device") &&
                                   Catch::Contains("runs.jsonl") && Catch::Contains("--resume"));
    const auto contents = results::read_jsonl(out / "runs.jsonl");
    CHECK_FALSE(contents.torn_tail);  // cut back to whole lines
    const auto kept = records_by_index(out);
    const auto reference = records_by_index(s.reference);
    CHECK(kept.size() >= 1);
    CHECK(kept.size() < total_runs);
    for (const auto& [index, record] : kept)
        CHECK(record == reference.at(index));
    // Space freed: the same tmpfs, larger.
    REQUIRE(mount("tmpfs", mount_point.c_str(), "tmpfs", MS_REMOUNT, "size=64m") == 0);
    s.finish_and_compare(out);
}
