// Shards and their merge: `starling run X.yaml --shard I/N` on the real executable, then
// `starling merge`, must give the directory one `--threads 1` run writes, and every bad input is
// refused with a message that names it, touching nothing.

#include "cluster_fixtures.hpp"
#include "experiment_fixtures.hpp"

#include "starling/core/error.hpp"
#include "starling/experiment/results.hpp"
#include "starling/experiment/results_directory.hpp"
#include "starling/experiment/shard.hpp"

#include <fmt/format.h>
#include <catch2/catch.hpp>

#include <set>

using namespace starling;
using starling::testing::csv_without_wall_time;
using starling::testing::jsonl_without_timing;
using starling::testing::manifest_without_timing;
using starling::testing::read_text;
using starling::testing::run_starling;

namespace {

// 2 problems x 2 algorithms x 4 runs = 16 runs of a few hundred evaluations each.
const char* const experiment = R"(
name: shard-test
seed: 11
runs: 4
termination: {iterations: 30}
problems:
  - {name: sphere, label: sphere-4, dimension: 4}
  - {name: rastrigin, label: rastrigin-3, dimension: 3}
algorithms:
  - {name: pso, population: 8}
  - {name: de, population: 8}
)";
constexpr std::size_t total_runs = 16;

std::string error_of(const std::string& text) {
    try {
        (void)parse_shard(text);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

// The three files a merge must reproduce, timing blanked, for comparison.
void check_same_results(const std::filesystem::path& a, const std::filesystem::path& b) {
    CHECK(jsonl_without_timing(read_text(a / "runs.jsonl")) ==
          jsonl_without_timing(read_text(b / "runs.jsonl")));
    CHECK(csv_without_wall_time(read_text(a / "runs.csv")) ==
          csv_without_wall_time(read_text(b / "runs.csv")));
    CHECK(manifest_without_timing(read_text(a / "manifest.json")) ==
          manifest_without_timing(read_text(b / "manifest.json")));
    for (const auto& entry : std::filesystem::directory_iterator(a / "problems"))
        CHECK(read_text(entry.path()) == read_text(b / "problems" / entry.path().filename()));
}

struct ShardedRun {
    testing::TemporaryDirectory tmp;
    std::filesystem::path file = tmp / "shard-test.yaml";
    std::filesystem::path reference = tmp / "reference";
    std::vector<std::filesystem::path> shards;

    ShardedRun() {
        testing::write_text(file, experiment);
        const auto one = run_starling(
            {"run", file.string(), "--out", reference.string(), "--threads", "1", "--quiet"});
        REQUIRE(one.status == 0);
        for (int i = 1; i <= 3; ++i) {
            shards.push_back(tmp / fmt::format("shard-{}", i));
            const auto out =
                run_starling({"run", file.string(), "--shard", fmt::format("{}/3", i), "--out",
                              shards.back().string(), "--threads", "1", "--quiet"});
            INFO(out.text);
            REQUIRE(out.status == 0);
        }
    }
    std::vector<std::string> merge_args(const std::vector<std::filesystem::path>& dirs,
                                        const std::filesystem::path& out) const {
        std::vector<std::string> args{"merge"};
        for (const auto& d : dirs)
            args.push_back(d.string());
        args.push_back("--out");
        args.push_back(out.string());
        return args;
    }
    // A copy of shard i (1-based) to damage.
    std::filesystem::path copy_of_shard(int i, const std::string& name) const {
        const auto copy = tmp / name;
        std::filesystem::copy(shards[std::size_t(i - 1)], copy,
                              std::filesystem::copy_options::recursive);
        return copy;
    }
};

}  // namespace

TEST_CASE("shard values I/N are read strictly", "[experiments][shard]") {
    CHECK(parse_shard("1/3") == Shard{1, 3});
    CHECK(parse_shard("3/3") == Shard{3, 3});
    CHECK(parse_shard("1/1") == Shard{1, 1});
    CHECK_THAT(error_of("0/3"), Catch::Contains("'0/3'") && Catch::Contains("between 1 and 3"));
    CHECK_THAT(error_of("4/3"), Catch::Contains("'4/3'") && Catch::Contains("between 1 and 3"));
    CHECK_THAT(error_of("a/b"), Catch::Contains("'a/b'") && Catch::Contains("expected I/N"));
    CHECK_THAT(error_of("3"), Catch::Contains("expected I/N"));
    CHECK_THAT(error_of("1/0"), Catch::Contains("N must be at least 1"));
    CHECK_THAT(error_of("-1/3"), Catch::Contains("expected I/N"));
    CHECK_THAT(error_of(" 1/3"), Catch::Contains("expected I/N"));
    CHECK_THAT(error_of("1/3x"), Catch::Contains("expected I/N"));
    CHECK_THAT(error_of("1/99999999999999999999999"), Catch::Contains("expected I/N"));
}

TEST_CASE("shards are disjoint, cover the matrix and differ in size by one run at most",
          "[experiments][shard]") {
    for (std::size_t total = 0; total <= 25; ++total)
        for (std::size_t n = 1; n <= 7; ++n) {
            std::vector<int> owners(total, 0);
            std::size_t smallest = total, largest = 0, counted = 0;
            for (std::size_t i = 1; i <= n; ++i) {
                const Shard shard{i, n};
                std::size_t size = 0;
                for (std::size_t r = 0; r < total; ++r)
                    if (shard.contains(r)) {
                        ++owners[r];
                        ++size;
                    }
                CHECK(size == shard.size(total));
                smallest = std::min(smallest, size);
                largest = std::max(largest, size);
                counted += size;
            }
            CHECK(counted == total);
            CHECK(std::all_of(owners.begin(), owners.end(), [](int o) { return o == 1; }));
            CHECK(largest - smallest <= 1);
        }
}

TEST_CASE("three shards merged are the directory of one run on one thread",
          "[experiments][shard][merge]") {
    ShardedRun s;
    // Each shard holds its share only, and says so in its manifest.
    std::set<std::uint64_t> seen;
    for (int i = 1; i <= 3; ++i) {
        const auto dir = s.shards[std::size_t(i - 1)];
        const auto manifest = results::read_json_file(dir / "manifest.json");
        CHECK(manifest["shard"] == nlohmann::json{{"index", i}, {"count", 3}});
        const auto records = results::read_jsonl(dir / "runs.jsonl").records;
        CHECK(records.size() == Shard{std::size_t(i), 3}.size(total_runs));
        for (const auto& r : records)
            CHECK(seen.insert(r["index"].get<std::uint64_t>()).second);
    }
    CHECK(seen.size() == total_runs);
    // A shard on two threads is the same shard.
    const auto two = s.tmp / "shard-1-two-threads";
    REQUIRE(run_starling({"run", s.file.string(), "--shard", "1/3", "--out", two.string(),
                          "--threads", "2", "-q"})
                .status == 0);
    CHECK(jsonl_without_timing(read_text(two / "runs.jsonl")) ==
          jsonl_without_timing(read_text(s.shards[0] / "runs.jsonl")));

    const auto merged = s.tmp / "merged";
    const auto out = run_starling(s.merge_args({s.shards[2], s.shards[0], s.shards[1]}, merged));
    INFO(out.text);
    REQUIRE(out.status == 0);
    CHECK_THAT(out.text, Catch::Contains("3 shards, 16 runs"));
    check_same_results(s.reference, merged);
    CHECK_FALSE(results::read_json_file(merged / "manifest.json").contains("shard"));

    // stats and report-free readers take it as any results directory.
    const auto stats = run_starling({"stats", merged.string(), "--table", "summary"});
    INFO(stats.text);
    CHECK(stats.status == 0);
    CHECK_THAT(stats.text, Catch::Contains("sphere-4") && Catch::Contains("rastrigin-3"));
    CHECK_THAT(stats.text, !Catch::Contains("unfinished"));
    CHECK(results::read_results(merged).records == total_runs);

    // A merge into a directory that is not empty is refused.
    const auto again = run_starling(s.merge_args(s.shards, merged));
    CHECK(again.status == 1);
    CHECK_THAT(again.text, Catch::Contains("not empty"));
}

TEST_CASE("merge refuses what cannot be joined, names it, and writes nothing",
          "[experiments][shard][merge]") {
    ShardedRun s;
    const auto out = s.tmp / "merged";
    const auto refused = [&](const std::vector<std::filesystem::path>& dirs) {
        const auto result = run_starling(s.merge_args(dirs, out));
        CHECK(result.status == 1);
        CHECK_FALSE(std::filesystem::exists(out));
        return result.text;
    };

    SECTION("a shard missing") {
        CHECK_THAT(refused({s.shards[0], s.shards[2]}), Catch::Contains("shard 2/3 is missing"));
    }
    SECTION("a shard given twice") {
        CHECK_THAT(refused({s.shards[0], s.shards[1], s.shards[1], s.shards[2]}),
                   Catch::Contains("are both shard 2/3"));
    }
    SECTION("a shard of another experiment") {
        auto other_file = s.tmp / "other.yaml";
        std::string text = experiment;
        text.replace(text.find("seed: 11"), 8, "seed: 12");
        testing::write_text(other_file, text);
        const auto other = s.tmp / "other-2";
        REQUIRE(run_starling({"run", other_file.string(), "--shard", "2/3", "--out", other.string(),
                              "--quiet"})
                    .status == 0);
        CHECK_THAT(refused({s.shards[0], other, s.shards[2]}),
                   Catch::Contains(other.string()) && Catch::Contains("different experiments") &&
                       Catch::Contains("/seed"));
    }
    SECTION("shards of another split") {
        const auto half = s.tmp / "half-1";
        REQUIRE(run_starling(
                    {"run", s.file.string(), "--shard", "1/2", "--out", half.string(), "--quiet"})
                    .status == 0);
        CHECK_THAT(refused({s.shards[0], half}),
                   Catch::Contains("shard 1/2") && Catch::Contains("shard 1/3"));
    }
    SECTION("a torn last line") {
        const auto torn = s.copy_of_shard(2, "torn-2");
        std::ofstream(torn / "runs.jsonl", std::ios::app) << R"({"index": 1, "prob)";
        CHECK_THAT(refused({s.shards[0], torn, s.shards[2]}),
                   Catch::Contains((torn / "runs.jsonl").string()) &&
                       Catch::Contains("torn line") && Catch::Contains("--resume"));
    }
    SECTION("a damaged line inside") {
        const auto damaged = s.copy_of_shard(3, "damaged-3");
        std::string text = read_text(damaged / "runs.jsonl");
        text.insert(text.find('\n') + 1, "{not json\n");
        testing::write_text(damaged / "runs.jsonl", text);
        CHECK_THAT(refused({s.shards[0], s.shards[1], damaged}),
                   Catch::Contains("line 2 is not a run record (not valid JSON)"));
    }
    SECTION("a run in two shards") {
        const auto overlapping = s.copy_of_shard(2, "overlap-2");
        const std::string first = read_text(s.shards[0] / "runs.jsonl");
        std::ofstream(overlapping / "runs.jsonl", std::ios::app)
            << first.substr(0, first.find('\n') + 1);
        CHECK_THAT(refused({s.shards[0], overlapping, s.shards[2]}),
                   Catch::Contains("run 0 is in both") && Catch::Contains("overlap"));
    }
    SECTION("a run missing from its shard") {
        const auto short_one = s.copy_of_shard(3, "short-3");
        std::string text = read_text(short_one / "runs.jsonl");
        text.erase(0, text.find('\n') + 1);  // run 2, the first of shard 3
        testing::write_text(short_one / "runs.jsonl", text);
        CHECK_THAT(
            refused({s.shards[0], s.shards[1], short_one}),
            Catch::Contains("lacks 1 of its 5 runs (index 2)") && Catch::Contains("--shard 3/3"));
    }
    SECTION("a directory that is not a shard") {
        CHECK_THAT(refused({s.shards[0], s.reference, s.shards[2]}),
                   Catch::Contains(fmt::format("{} is not a shard", s.reference.string())));
    }
    SECTION("a shard a job is writing") {
        const DirectoryLock busy(s.shards[1]);
        CHECK_THAT(refused(s.shards),
                   Catch::Contains(fmt::format("{} is being written by another starling job",
                                               s.shards[1].string())) &&
                       Catch::Contains(fmt::format("pid {}", ::getpid())));
    }
}

TEST_CASE("bad shard values and a shard resumed as another touch nothing", "[experiments][shard]") {
    testing::TemporaryDirectory tmp;
    const auto file = tmp / "shard-test.yaml";
    testing::write_text(file, experiment);
    const auto out = tmp / "out";
    for (const std::string bad : {"0/3", "4/3", "a/b"}) {
        const auto result =
            run_starling({"run", file.string(), "--shard", bad, "--out", out.string(), "--quiet"});
        CHECK(result.status == 1);
        CHECK_THAT(result.text, Catch::Contains(fmt::format("--shard '{}'", bad)));
        CHECK_FALSE(std::filesystem::exists(out));
    }

    REQUIRE(run_starling({"run", file.string(), "--shard", "2/3", "--out", out.string(), "-q"})
                .status == 0);
    const std::string before = read_text(out / "runs.jsonl");
    const auto other = run_starling(
        {"run", file.string(), "--shard", "1/3", "--out", out.string(), "--resume", "-q"});
    CHECK(other.status == 1);
    CHECK_THAT(other.text, Catch::Contains("it holds shard 2/3, not shard 1/3"));
    const auto whole =
        run_starling({"run", file.string(), "--out", out.string(), "--resume", "-q"});
    CHECK(whole.status == 1);
    CHECK_THAT(whole.text, Catch::Contains("resume it with --shard 2/3"));
    CHECK(read_text(out / "runs.jsonl") == before);
    // The right shard resumes (nothing left to do) and keeps its runs.
    CHECK(run_starling(
              {"run", file.string(), "--shard", "2/3", "--out", out.string(), "--resume", "-q"})
              .status == 0);
    CHECK(read_text(out / "runs.jsonl") == before);
}

TEST_CASE("a results directory another job is writing is refused, naming that job",
          "[experiments][lock]") {
    testing::TemporaryDirectory tmp;
    const auto file = tmp / "shard-test.yaml";
    testing::write_text(file, experiment);
    const auto out = tmp / "out";
    REQUIRE(run_starling({"run", file.string(), "--out", out.string(), "--shard", "1/2", "-q"})
                .status == 0);
    const std::string before = read_text(out / "runs.jsonl");
    const std::string manifest = read_text(out / "manifest.json");
    {
        const DirectoryLock busy(out);
        for (const std::vector<std::string>& args :
             {std::vector<std::string>{"run", file.string(), "--out", out.string(), "--shard",
                                       "1/2", "--resume", "-q"},
              std::vector<std::string>{"run", file.string(), "--out", out.string(), "-q"}}) {
            const auto result = run_starling(args);
            CHECK(result.status == 1);
            CHECK_THAT(result.text,
                       Catch::Contains(fmt::format("{} is being written by another starling job",
                                                   out.string())) &&
                           Catch::Contains(fmt::format("pid {}", ::getpid())));
        }
        CHECK(read_text(out / "runs.jsonl") == before);
        CHECK(read_text(out / "manifest.json") == manifest);
    }
    // Once the job is gone, its lock goes with it.
    CHECK(run_starling(
              {"run", file.string(), "--out", out.string(), "--shard", "1/2", "--resume", "-q"})
              .status == 0);
}

TEST_CASE("runs.jsonl ends in index order whatever the threads", "[experiments][shard]") {
    testing::TemporaryDirectory tmp;
    const auto file = tmp / "shard-test.yaml";
    testing::write_text(file, experiment);
    REQUIRE(run_starling(
                {"run", file.string(), "--out", (tmp / "one").string(), "--threads", "1", "-q"})
                .status == 0);
    REQUIRE(run_starling(
                {"run", file.string(), "--out", (tmp / "four").string(), "--threads", "4", "-q"})
                .status == 0);
    CHECK(jsonl_without_timing(read_text(tmp / "one" / "runs.jsonl")) ==
          jsonl_without_timing(read_text(tmp / "four" / "runs.jsonl")));
    std::uint64_t expected = 0;
    for (const auto& r : results::read_jsonl(tmp / "four" / "runs.jsonl").records)
        CHECK(r["index"].get<std::uint64_t>() == expected++);
}

TEST_CASE("more shards than runs: the empty shards merge too", "[experiments][shard][merge]") {
    testing::TemporaryDirectory tmp;
    const auto file = tmp / "two.yaml";
    testing::write_text(file,
                        "name: two\nruns: 2\ntermination: {iterations: 5}\n"
                        "problems: [{name: sphere, dimension: 2}]\n"
                        "algorithms: [{name: pso, population: 4}]\n");
    REQUIRE(run_starling(
                {"run", file.string(), "--out", (tmp / "one").string(), "--threads", "1", "-q"})
                .status == 0);
    std::vector<std::string> merge{"merge"};
    for (int i = 1; i <= 3; ++i) {
        const auto dir = tmp / fmt::format("part-{}", i);
        REQUIRE(run_starling({"run", file.string(), "--shard", fmt::format("{}/3", i), "--out",
                              dir.string(), "--threads", "1", "-q"})
                    .status == 0);
        merge.push_back(dir.string());
    }
    CHECK(results::read_jsonl(tmp / "part-3" / "runs.jsonl").records.empty());
    merge.insert(merge.end(), {"--out", (tmp / "merged").string()});
    const auto out = run_starling(merge);
    INFO(out.text);
    REQUIRE(out.status == 0);
    check_same_results(tmp / "one", tmp / "merged");
}
