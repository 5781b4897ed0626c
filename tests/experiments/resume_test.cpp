// The real thing: a `starling run` child process killed with SIGKILL in the middle of an
// experiment, then `starling run --resume` on its directory, must end with the results of an
// uninterrupted run.

#include "child_process.hpp"

#include "starling/experiment/results.hpp"

#include <catch2/catch.hpp>

#include <signal.h>

#include <chrono>
#include <thread>

using namespace starling;
using starling::testing::csv_without_wall_time;
using starling::testing::lines_in;
using starling::testing::read_text;
using starling::testing::spawn_starling;
using starling::testing::wait_for;

namespace {

// 2 problems x 2 algorithms x 10 runs of a few thousand evaluations each: long enough to be
// killed in the middle, short enough for the sanitizer build.
const char* const experiment = R"(
name: kill-test
seed: 5
runs: 10
termination: {iterations: 300}
problems:
  - {name: sphere, label: sphere-8, dimension: 8}
  - {name: sphere, label: sphere-12, dimension: 12}
algorithms:
  - {name: pso, population: 16}
  - {name: spso, population: 16, encoding: hyperspherical}
)";
constexpr std::size_t total_runs = 40;

}  // namespace

TEST_CASE("a run killed with SIGKILL resumes to the uninterrupted result",
          "[experiments][resume]") {
    testing::TemporaryDirectory tmp;
    const auto file = tmp / "kill-test.yaml";
    testing::write_text(file, experiment);
    const auto reference = tmp / "reference";
    const auto killed = tmp / "killed";

    // The uninterrupted result.
    const int done = wait_for(spawn_starling(
        {"run", file.string(), "--out", reference.string(), "--threads", "2", "--quiet"}));
    REQUIRE(WIFEXITED(done));
    REQUIRE(WEXITSTATUS(done) == 0);
    REQUIRE(lines_in(reference / "runs.jsonl") == total_runs);

    // The same on one thread, killed once a few runs are on disk.
    const pid_t child = spawn_starling(
        {"run", file.string(), "--out", killed.string(), "--threads", "1", "--quiet"});
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (lines_in(killed / "runs.jsonl") < 3 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    REQUIRE(kill(child, SIGKILL) == 0);
    const int status = wait_for(child);
    // The child must really have been killed in the middle, not have finished first.
    REQUIRE(WIFSIGNALED(status));
    REQUIRE(WTERMSIG(status) == SIGKILL);
    const std::size_t finished_before = results::read_jsonl(killed / "runs.jsonl").records.size();
    INFO("runs finished when killed: " << finished_before);
    REQUIRE(finished_before >= 3);
    REQUIRE(finished_before < total_runs);
    CHECK_FALSE(std::filesystem::exists(killed / "runs.csv"));
    CHECK(results::read_json_file(killed / "manifest.json")["finished"].is_null());
    const std::string before = read_text(killed / "runs.jsonl");
    const auto valid = results::read_jsonl(killed / "runs.jsonl").valid_bytes;

    // Without --resume the directory is refused and left alone.
    const int refused =
        wait_for(spawn_starling({"run", file.string(), "--out", killed.string(), "--quiet"}));
    CHECK(WIFEXITED(refused));
    CHECK(WEXITSTATUS(refused) != 0);
    CHECK(read_text(killed / "runs.jsonl") == before);

    const int resumed = wait_for(spawn_starling(
        {"run", file.string(), "--out", killed.string(), "--threads", "2", "--resume", "--quiet"}));
    REQUIRE(WIFEXITED(resumed));
    REQUIRE(WEXITSTATUS(resumed) == 0);
    const std::string after = read_text(killed / "runs.jsonl");
    CHECK(after.substr(0, valid) == before.substr(0, valid));  // finished runs kept, not redone
    CHECK(lines_in(killed / "runs.jsonl") == total_runs);
    CHECK(csv_without_wall_time(read_text(killed / "runs.csv")) ==
          csv_without_wall_time(read_text(reference / "runs.csv")));
    CHECK(results::read_json_file(killed / "manifest.json")["finished"].is_string());
}

TEST_CASE("resume: with a changed experiment file is refused", "[experiments][resume]") {
    testing::TemporaryDirectory tmp;
    const auto file = tmp / "small.yaml";
    testing::write_text(file,
                        "runs: 2\ntermination: {iterations: 5}\n"
                        "problems: [{name: sphere, dimension: 3}]\n"
                        "algorithms: [{name: pso, population: 4}]\n");
    const auto out = tmp / "out";
    const int first = wait_for(spawn_starling({"run", file.string(), "--out", out.string(), "-q"}));
    REQUIRE(WIFEXITED(first));
    REQUIRE(WEXITSTATUS(first) == 0);
    testing::write_text(file,
                        "runs: 3\ntermination: {iterations: 5}\n"
                        "problems: [{name: sphere, dimension: 3}]\n"
                        "algorithms: [{name: pso, population: 4}]\n");
    const std::string before = read_text(out / "runs.jsonl");
    const int second =
        wait_for(spawn_starling({"run", file.string(), "--out", out.string(), "--resume", "-q"}));
    CHECK(WIFEXITED(second));
    CHECK(WEXITSTATUS(second) == 1);
    CHECK(read_text(out / "runs.jsonl") == before);
}
