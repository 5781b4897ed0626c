// `mpirun -n K starling run` on localhost (oversubscribed: the machine may have fewer cores than
// ranks): the same bytes as `starling run --threads 1` for every K, a whole job killed at a
// third and resumed under MPI, a rank killed and named on --resume, and the refusals.

#include "child_process.hpp"
#include "cluster_fixtures.hpp"
#include "experiment_fixtures.hpp"

#include "starling/experiment/results.hpp"
#include "starling/experiment/results_directory.hpp"

#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>

#include <fmt/format.h>

#include <chrono>
#include <thread>

using namespace starling;
using starling::testing::csv_without_wall_time;
using starling::testing::jsonl_without_timing;
using starling::testing::lines_in;
using starling::testing::manifest_without_timing;
using starling::testing::quoted;
using starling::testing::read_text;
using starling::testing::run_command;
using starling::testing::run_starling;

namespace {

// 2 problems x 2 algorithms x 8 runs of a few thousand evaluations each.
const char* const experiment = R"(
name: mpi-test
seed: 23
runs: 8
termination: {iterations: 250}
problems:
  - {name: sphere, label: sphere-6, dimension: 6}
  - {name: rastrigin, label: rastrigin-5, dimension: 5}
algorithms:
  - {name: pso, population: 16}
  - {name: de, population: 16}
)";
constexpr std::size_t total_runs = 32;

// The same matrix with ten times the iterations (a run takes milliseconds rather than a fraction
// of one), for the tests that kill a job part-way: on a fast machine the short runs of the other
// could all finish between the moment a test sees a run going and the moment its kill lands.
std::string slow_experiment() {
    std::string text = experiment;
    const std::string from = "{iterations: 250}";
    text.replace(text.find(from), from.size(), "{iterations: 2500}");
    return text;
}

// mpirun's options for a test on one machine: as many ranks as asked whatever the cores, as
// root in CI, shared memory without the single-copy mechanism containers forbid. Leak checks
// are off in the ranks: Open MPI keeps memory to the end on purpose.
std::vector<std::string> mpirun(int ranks) {
    return {MPIEXEC_EXECUTABLE,
            "--oversubscribe",
            "--allow-run-as-root",
            "--mca",
            "btl_vader_single_copy_mechanism",
            "none",
            "-x",
            "ASAN_OPTIONS=detect_leaks=0",
            "-n",
            std::to_string(ranks),
            STARLING_EXECUTABLE};
}

std::string command_line(const std::vector<std::string>& words) {
    std::string line;
    for (const auto& w : words) {
        if (!line.empty()) line += ' ';
        line += quoted(w);
    }
    return line;
}

testing::CommandOutput run_mpi(int ranks, const std::vector<std::string>& args) {
    auto words = mpirun(ranks);
    words.insert(words.end(), args.begin(), args.end());
    return run_command(command_line(words));
}

// Starts mpirun, its output (both streams) to `output` (default: discarded); returns its pid.
pid_t spawn_mpi(int ranks, const std::vector<std::string>& args,
                const std::string& output = "/dev/null") {
    auto words = mpirun(ranks);
    words.insert(words.end(), args.begin(), args.end());
    return testing::spawn_process(std::move(words), output, output);
}

void wait_for_lines(const std::filesystem::path& file, std::size_t lines) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (lines_in(file) < lines && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

void check_same_results(const std::filesystem::path& a, const std::filesystem::path& b) {
    CHECK(jsonl_without_timing(read_text(a / "runs.jsonl")) ==
          jsonl_without_timing(read_text(b / "runs.jsonl")));
    CHECK(csv_without_wall_time(read_text(a / "runs.csv")) ==
          csv_without_wall_time(read_text(b / "runs.csv")));
    CHECK(manifest_without_timing(read_text(a / "manifest.json")) ==
          manifest_without_timing(read_text(b / "manifest.json")));
    CHECK_FALSE(std::filesystem::exists(b / ranks_file_name));
}

struct Reference {
    testing::TemporaryDirectory tmp;
    std::filesystem::path file = tmp / "mpi-test.yaml";
    std::filesystem::path one = tmp / "one-thread";
    explicit Reference(const std::string& text = experiment) {
        testing::write_text(file, text);
        const auto out =
            run_starling({"run", file.string(), "--out", one.string(), "--threads", "1", "-q"});
        INFO(out.text);
        REQUIRE(out.status == 0);
        REQUIRE(lines_in(one / "runs.jsonl") == total_runs);
    }
};

}  // namespace

TEST_CASE("starling --version says MPI is built in", "[mpi]") {
    const auto out = run_starling({"--version"});
    CHECK(out.status == 0);
    CHECK_THAT(out.text, Catch::Contains("MPI: ") && !Catch::Contains("not built in"));
}

TEST_CASE("mpirun -n K writes the bytes of one thread, for K = 1, 2, 3", "[mpi]") {
    Reference ref;
    for (int ranks : {1, 2, 3}) {
        const auto dir = ref.tmp / fmt::format("ranks-{}", ranks);
        const auto out =
            run_mpi(ranks, {"run", ref.file.string(), "--out", dir.string(), "--threads", "1"});
        INFO("ranks: " << ranks << "\n" << out.text);
        REQUIRE(out.status == 0);
        CHECK_THAT(out.text, Catch::Contains(fmt::format("{} MPI ranks x 1 threads", ranks)));
        check_same_results(ref.one, dir);
    }
    // Two threads per rank change nothing but the manifest's thread count.
    const auto two = ref.tmp / "ranks-2-threads-2";
    const auto out =
        run_mpi(2, {"run", ref.file.string(), "--out", two.string(), "--threads", "2", "-q"});
    INFO(out.text);
    REQUIRE(out.status == 0);
    CHECK(jsonl_without_timing(read_text(two / "runs.jsonl")) ==
          jsonl_without_timing(read_text(ref.one / "runs.jsonl")));
    CHECK(csv_without_wall_time(read_text(two / "runs.csv")) ==
          csv_without_wall_time(read_text(ref.one / "runs.csv")));
}

TEST_CASE("an MPI job killed at a third resumes under MPI to the same bytes", "[mpi][resume]") {
    Reference ref(slow_experiment());
    const auto dir = ref.tmp / "killed";
    const pid_t job =
        spawn_mpi(3, {"run", ref.file.string(), "--out", dir.string(), "--threads", "1", "-q"});
    wait_for_lines(dir / "runs.jsonl", total_runs / 3);
    // Every process of the job at once, as a crashed node or a hard kill would: each rank
    // (ranks.json names their pids) and mpirun.
    const auto ranks = results::read_json_file(dir / ranks_file_name);
    REQUIRE(ranks["ranks"].size() == 3);
    for (const auto& r : ranks["ranks"])
        CHECK(kill(pid_t(r["pid"].get<long>()), SIGKILL) == 0);
    CHECK(kill(job, SIGKILL) == 0);
    int status = 0;
    REQUIRE(waitpid(job, &status, 0) == job);
    REQUIRE(WIFSIGNALED(status));
    const auto before = results::read_jsonl(dir / "runs.jsonl", true);
    INFO("runs finished when killed: " << before.records.size());
    REQUIRE(before.records.size() >= total_runs / 3);
    REQUIRE(before.records.size() < total_runs);
    CHECK(results::read_json_file(dir / "manifest.json")["finished"].is_null());

    const auto resumed =
        run_mpi(3, {"run", ref.file.string(), "--out", dir.string(), "--threads", "1", "--resume"});
    INFO(resumed.text);
    REQUIRE(resumed.status == 0);
    CHECK_THAT(resumed.text, Catch::Contains(fmt::format("{} found done", before.records.size())));
    check_same_results(ref.one, dir);
    // The runs finished before the kill were kept as they were (wall time included), not redone.
    const std::string after = read_text(dir / "runs.jsonl");
    for (const auto& line : before.lines)
        CHECK(after.find(line) != std::string::npos);
}

TEST_CASE("SIGINT or SIGTERM to rank 0 stops it between two lines, and --resume completes",
          "[mpi][resume]") {
    Reference ref(slow_experiment());
    // SIGTERM is what mpirun sends every rank on a Ctrl-C (after a delay of its own, too long
    // to test here) and what a batch scheduler sends at the time limit; SIGINT is a Ctrl-C that
    // reaches the ranks' process group.
    for (const int signal_number : {SIGINT, SIGTERM}) {
        const std::string name = signal_number == SIGINT ? "SIGINT" : "SIGTERM";
        const auto dir = ref.tmp / name;
        const auto log = ref.tmp / (name + ".log");
        const pid_t job =
            spawn_mpi(2, {"run", ref.file.string(), "--out", dir.string(), "--threads", "1", "-q"},
                      log.string());
        wait_for_lines(dir / "runs.jsonl", total_runs / 4);
        const auto ranks = results::read_json_file(dir / ranks_file_name);
        REQUIRE(kill(pid_t(ranks["ranks"][0]["pid"].get<long>()), signal_number) == 0);
        int status = 0;
        REQUIRE(waitpid(job, &status, 0) == job);
        CHECK(!(WIFEXITED(status) && WEXITSTATUS(status) == 0));
        const std::string said = read_text(log);
        INFO(name << "\n" << said);
        CHECK_THAT(said, Catch::Contains("rank 0 stopped by " + name) &&
                             Catch::Contains("they are kept in " + dir.string()) &&
                             Catch::Contains("--resume"));
        // The stop came between two lines: the file ends in a whole record.
        const auto before = results::read_jsonl(dir / "runs.jsonl", true);
        CHECK_FALSE(before.torn_tail);
        REQUIRE(before.records.size() >= total_runs / 4);
        REQUIRE(before.records.size() < total_runs);

        const auto resumed = run_mpi(
            2, {"run", ref.file.string(), "--out", dir.string(), "--threads", "1", "--resume"});
        INFO(resumed.text);
        REQUIRE(resumed.status == 0);
        CHECK_THAT(resumed.text,
                   Catch::Contains(fmt::format("{} found done", before.records.size())));
        check_same_results(ref.one, dir);
    }
}

TEST_CASE("a rank that dies is named with its run, and --resume redoes that run", "[mpi][resume]") {
    Reference ref(slow_experiment());
    std::filesystem::path dir;
    long victim = 0;
    std::size_t its_run = 0;
    results::JsonlContents before;
    // The kill races the job: rank 2 may end its last run, or the whole job may end, between the
    // look at ranks.json and the kill. Such an attempt tests nothing and is made again; a kill
    // that lands is what the assertions below are about.
    for (int attempt = 1; attempt <= 4; ++attempt) {
        dir = ref.tmp / fmt::format("rank-died-{}", attempt);
        const pid_t job =
            spawn_mpi(3, {"run", ref.file.string(), "--out", dir.string(), "--threads", "1", "-q"});
        // Wait until rank 2 is running a run, then kill that rank alone.
        victim = 0;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
        while (!victim && std::chrono::steady_clock::now() < deadline) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
            if (lines_in(dir / "runs.jsonl") < 2) continue;
            nlohmann::json ranks;
            try {
                ranks = results::read_json_file(dir / ranks_file_name);
            } catch (const std::exception&) {
                continue;
            }
            for (const auto& r : ranks["ranks"])
                if (r["rank"] == 2 && !r["runs"].empty()) {
                    victim = r["pid"].get<long>();
                    its_run = r["runs"][0].get<std::size_t>();
                }
        }
        REQUIRE(victim > 0);
        const bool killed = kill(pid_t(victim), SIGKILL) == 0;
        int status = 0;
        REQUIRE(waitpid(job, &status, 0) == job);
        before = results::read_jsonl(dir / "runs.jsonl");
        const bool job_ended_well = WIFEXITED(status) && WEXITSTATUS(status) == 0;
        if (killed && !job_ended_well && before.records.size() < total_runs) break;
        WARN("attempt " << attempt << ": the kill came too late (rank 2 "
                        << (killed ? "was killed" : "had ended") << ", the job "
                        << (job_ended_well ? "ended well" : "failed") << ", "
                        << before.records.size() << " of " << total_runs << " runs done)");
        victim = 0;
    }
    REQUIRE(victim > 0);  // one of the attempts killed rank 2 while the job was running
    INFO("runs finished when rank 2 was killed: " << before.records.size());

    const auto resumed =
        run_mpi(2, {"run", ref.file.string(), "--out", dir.string(), "--threads", "1", "--resume"});
    INFO(resumed.text);
    REQUIRE(resumed.status == 0);
    CHECK_THAT(resumed.text, Catch::Contains("stopped with"));
    // The run it was seen running is named with its rank, unless it finished in the moment
    // between the look and the kill.
    bool finished = false;
    for (const auto& r : before.records)
        finished |= r["index"].get<std::size_t>() == its_run;
    if (!finished)
        CHECK_THAT(resumed.text, Catch::Contains(fmt::format("run {} (", its_run)) &&
                                     Catch::Contains("on rank 2 (") &&
                                     Catch::Contains(fmt::format(", pid {})", victim)));
    check_same_results(ref.one, dir);
}

TEST_CASE("under mpirun: --shard, a locked directory and a bad file are refused once", "[mpi]") {
    Reference ref;
    const auto dir = ref.tmp / "refused";
    const auto shard =
        run_mpi(3, {"run", ref.file.string(), "--out", dir.string(), "--shard", "1/3"});
    CHECK(shard.status != 0);
    CHECK_THAT(shard.text, Catch::Contains("--shard 1/3 cannot be used under mpirun"));
    CHECK_FALSE(std::filesystem::exists(dir));

    {
        const DirectoryLock busy(ref.one);
        const std::string before = read_text(ref.one / "runs.jsonl");
        const auto locked =
            run_mpi(2, {"run", ref.file.string(), "--out", ref.one.string(), "--resume", "-q"});
        CHECK(locked.status != 0);
        CHECK_THAT(locked.text, Catch::Contains("is being written by another starling job"));
        CHECK(read_text(ref.one / "runs.jsonl") == before);
    }

    const auto bad = ref.tmp / "bad.yaml";
    testing::write_text(bad, "runs: 0\nproblems: [sphere]\nalgorithms: [pso]\n");
    const auto refused = run_mpi(3, {"run", bad.string(), "--out", dir.string()});
    CHECK(refused.status != 0);
    // Said once, by rank 0, not once per rank.
    const std::string message = "key 'runs'";
    const auto first = refused.text.find(message);
    REQUIRE(first != std::string::npos);
    CHECK(refused.text.find(message, first + 1) == std::string::npos);
    CHECK_FALSE(std::filesystem::exists(dir));
}
