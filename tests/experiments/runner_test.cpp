// The runner in process: the results directory it writes, its independence of the number of
// threads, and the rules for existing directories and --resume (torn lines simulated here; the
// real SIGKILL is in resume_test.cpp).

#include "experiment_fixtures.hpp"

#include "starling/experiment/results.hpp"
#include "starling/experiment/runner.hpp"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace starling;
using nlohmann::json;
using starling::testing::csv_without_wall_time;
using starling::testing::read_text;
using starling::testing::TemporaryDirectory;

namespace {

const char* const two_problems = R"(
name: runner-test
seed: 11
runs: 3
termination: {iterations: 15}
problems:
  - {name: quadratic, label: q3, dimension: 3, cliff: 1.0}
  - {name: quadratic, label: q5, dimension: 5}
algorithms:
  - {name: pso, population: 12}
  - {name: spso, population: 12, encoding: hyperspherical}
  - {name: theta-pso, population: 12, termination: {evaluations: 100}}
)";

RunnerOutcome run_into(const Experiment& e, const std::filesystem::path& dir, std::size_t threads,
                       bool resume = false) {
    RunnerOptions options;
    options.output_directory = dir;
    options.threads = threads;
    options.resume = resume;
    return run_experiment_matrix(e, testing::test_registry(), options);
}

std::vector<json> records_without_wall_time(const std::filesystem::path& dir) {
    auto records = results::read_jsonl(dir / "runs.jsonl").records;
    for (auto& r : records)
        r.erase("wall_seconds");
    std::sort(records.begin(), records.end(),
              [](const json& a, const json& b) { return a["index"] < b["index"]; });
    return records;
}

std::size_t count_lines(const std::string& text) {
    return std::size_t(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace

TEST_CASE("the results directory holds what docs/results-format.md says", "[experiments][runner]") {
    const Registry registry = testing::test_registry();
    const Experiment e = testing::parse_text(two_problems, registry);
    TemporaryDirectory tmp;
    const auto dir = tmp / "out";
    const RunnerOutcome outcome = run_into(e, dir, 2);
    CHECK(outcome.runs_total == 18);
    CHECK(outcome.runs_done_now == 18);
    CHECK(outcome.records.size() == 18);

    const json manifest = results::read_json_file(dir / "manifest.json");
    CHECK(manifest["format"] == 1);
    CHECK(manifest["runs_total"] == 18);
    CHECK(manifest["threads"] == 2);
    CHECK(manifest["finished"].is_string());
    CHECK(manifest["started"].get<std::string>().back() == 'Z');
    for (const char* key : {"version", "commit", "compiler"})
        CHECK(manifest["starling"][key].is_string());
    for (const char* key : {"hostname", "cores", "os"})
        CHECK(manifest["machine"].contains(key));
    CHECK(manifest["experiment"] == to_json(e));

    const auto records = results::read_jsonl(dir / "runs.jsonl").records;
    REQUIRE(records.size() == 18);
    for (const json& r : records) {
        for (const char* key :
             {"index", "problem", "algorithm", "algorithm_name", "encoding", "run", "seed",
              "best_fitness", "feasible", "terms", "solution", "genotype", "decision", "trace",
              "evaluations", "iterations", "stop_reason", "wall_seconds"})
            CHECK(r.contains(key));
        const auto spec = expand_runs(e)[r["index"].get<std::size_t>()];
        CHECK(r["seed"] == spec.seed);
        CHECK(r["run"] == spec.run);
        CHECK(r["trace"]["iteration"].size() == r["trace"]["best"].size());
        CHECK(r["terms"].contains("squares"));
    }
    const json theta = records[0]["algorithm"] == "theta-pso" ? records[0] : [&] {
        for (const auto& r : records)
            if (r["algorithm"] == "theta-pso") return r;
        return json();
    }();
    CHECK(theta["evaluations"] == 100);  // its own termination
    CHECK(theta["stop_reason"] == "evaluations");
    CHECK(theta["encoding"] == "phase-angle");

    const std::string csv = read_text(dir / "runs.csv");
    CHECK(csv.rfind("index,problem,algorithm,algorithm_name,encoding,run,seed,best_fitness,"
                    "feasible,violation,evaluations,iterations,stop_reason,wall_seconds,term_first,"
                    "term_squares\n",
                    0) == 0);
    CHECK(count_lines(csv) == 19);
    CHECK(csv.find("\n0,q3,pso,pso,cartesian,0,") != std::string::npos);  // sorted by index

    const json problem = results::read_json_file(dir / "problems" / "q5.json");
    CHECK(problem["label"] == "q5");
    CHECK(problem["name"] == "quadratic");
    CHECK(problem["parameters"]["dimension"] == 5);
    CHECK(problem["dimension"] == 5);
    CHECK(problem.contains("metadata"));
}

TEST_CASE("1 thread and 2 threads give the same results", "[experiments][runner]") {
    const Registry registry = testing::test_registry();
    const Experiment e = testing::parse_text(two_problems, registry);
    TemporaryDirectory tmp;
    testing::shared_use_counter()->store(0);
    run_into(e, tmp / "one", 1);
    run_into(e, tmp / "two", 2);
    // No problem object was ever used by two threads at once.
    CHECK(testing::shared_use_counter()->load() == 0);
    const std::string one = read_text(tmp / "one" / "runs.csv");
    const std::string two = read_text(tmp / "two" / "runs.csv");
    REQUIRE(count_lines(one) == 19);
    CHECK(csv_without_wall_time(one) == csv_without_wall_time(two));
    CHECK(one != csv_without_wall_time(one));  // the column really was there
    CHECK(records_without_wall_time(tmp / "one") == records_without_wall_time(tmp / "two"));
    // More threads than runs is fine too.
    run_into(e, tmp / "many", 64);
    CHECK(csv_without_wall_time(read_text(tmp / "many" / "runs.csv")) ==
          csv_without_wall_time(one));
}

TEST_CASE("infinite values are null in JSON and inf in CSV", "[experiments][runner]") {
    const Registry registry = testing::test_registry();
    const Experiment e = testing::parse_text(
        "runs: 2\ntermination: {iterations: 2}\nproblems: [void]\n"
        "algorithms: [{name: pso, population: 4}]\n",
        registry);
    TemporaryDirectory tmp;
    run_into(e, tmp / "out", 1);
    const auto records = results::read_jsonl(tmp / "out" / "runs.jsonl").records;
    REQUIRE(records.size() == 2);
    CHECK(records[0]["best_fitness"].is_null());
    CHECK(records[0]["feasible"] == false);
    CHECK(records[0]["trace"]["best"][0].is_null());
    const std::string csv = read_text(tmp / "out" / "runs.csv");
    CHECK(csv.find(",inf,false,") != std::string::npos);
}

TEST_CASE("trace_every thins the trace but keeps the first and last iteration",
          "[experiments][runner]") {
    const Registry registry = testing::test_registry();
    const Experiment e = testing::parse_text(
        "runs: 1\ntrace_every: 4\ntermination: {iterations: 10}\nproblems: [quadratic]\n"
        "algorithms: [{name: pso, population: 4}]\n",
        registry);
    TemporaryDirectory tmp;
    run_into(e, tmp / "out", 1);
    const auto r = results::read_jsonl(tmp / "out" / "runs.jsonl").records.at(0);
    CHECK(r["trace"]["iteration"] == json::array({0, 4, 8, 10}));
    CHECK(r["trace"]["evaluations"] == json::array({4, 20, 36, 44}));
}

TEST_CASE("an existing directory is never overwritten without --resume", "[experiments][runner]") {
    const Registry registry = testing::test_registry();
    const Experiment e = testing::parse_text(two_problems, registry);
    TemporaryDirectory tmp;
    const auto dir = tmp / "out";
    std::filesystem::create_directories(dir);
    testing::write_text(dir / "notes.txt", "mine");
    CHECK_THROWS_WITH(run_into(e, dir, 1),
                      Catch::Contains("already holds results") && Catch::Contains("--resume"));
    CHECK(read_text(dir / "notes.txt") == "mine");
    CHECK_THROWS_WITH(run_into(e, dir, 1, true), Catch::Contains("no manifest.json"));
    // An empty directory is fine, and --resume on a missing one starts it.
    std::filesystem::create_directories(tmp / "empty");
    CHECK(run_into(e, tmp / "empty", 2).runs_done_now == 18);
    CHECK(run_into(e, tmp / "fresh", 2, true).runs_done_now == 18);
    CHECK_THROWS_WITH(run_into(e, tmp / "empty", 2), Catch::Contains("already holds results"));
}

TEST_CASE("resume: a directory killed before its manifest was written starts afresh",
          "[experiments][runner]") {
    const Registry registry = testing::test_registry();
    const Experiment e = testing::parse_text(two_problems, registry);
    TemporaryDirectory tmp;
    const auto dir = tmp / "out";
    std::filesystem::create_directories(dir / "problems");
    testing::write_text(dir / "runs.jsonl", "");
    testing::write_text(dir / "problems" / "q3.json", "{}");
    testing::write_text(dir / "manifest.json.tmp", "{\"half");
    CHECK(run_into(e, dir, 1, true).runs_done_now == 18);
    // Anything more, and it is not starling's to take over.
    const auto other = tmp / "other";
    std::filesystem::create_directories(other / "problems");
    testing::write_text(other / "problems" / "notes.txt", "mine");
    CHECK_THROWS_WITH(run_into(e, other, 1, true), Catch::Contains("no manifest.json"));
}

TEST_CASE("resume: refuses another experiment and redoes nothing when complete",
          "[experiments][runner]") {
    const Registry registry = testing::test_registry();
    const Experiment e = testing::parse_text(two_problems, registry);
    TemporaryDirectory tmp;
    const auto dir = tmp / "out";
    run_into(e, dir, 2);
    const std::string jsonl = read_text(dir / "runs.jsonl");

    std::string changed = two_problems;
    changed.replace(changed.find("population: 12"), 14, "population: 13");
    const Experiment other = testing::parse_text(changed, registry);
    CHECK_THROWS_WITH(run_into(other, dir, 2, true),
                      Catch::Contains("another experiment") &&
                          Catch::Contains("/algorithms/0/parameters/population"));
    std::string reseeded = two_problems;
    reseeded.replace(reseeded.find("seed: 11"), 8, "seed: 12");
    CHECK_THROWS_WITH(run_into(testing::parse_text(reseeded, registry), dir, 2, true),
                      Catch::Contains("/seed"));

    // The same experiment read from another file is the same experiment.
    const Experiment moved = testing::parse_text(two_problems, registry, "elsewhere/copy.yaml");
    const RunnerOutcome again = run_into(moved, dir, 2, true);
    CHECK(again.runs_done_before == 18);
    CHECK(again.runs_done_now == 0);
    CHECK(read_text(dir / "runs.jsonl") == jsonl);
}

TEST_CASE("resume: drops a torn last line and redoes only the unfinished runs",
          "[experiments][runner]") {
    const Registry registry = testing::test_registry();
    const Experiment e = testing::parse_text(two_problems, registry);
    TemporaryDirectory tmp;
    const auto reference = tmp / "reference";
    run_into(e, reference, 2);
    const std::string full = read_text(reference / "runs.jsonl");

    // What a kill leaves: the first 7 lines whole, the 8th cut in the middle, no runs.csv, the
    // manifest unfinished.
    const auto dir = tmp / "killed";
    std::filesystem::create_directories(dir / "problems");
    std::size_t end_of_seven = 0;
    for (int i = 0; i < 7; ++i)
        end_of_seven = full.find('\n', end_of_seven) + 1;
    const std::size_t end_of_eight = full.find('\n', end_of_seven) + 1;
    const std::string kept = full.substr(0, end_of_seven);
    testing::write_text(dir / "runs.jsonl",
                        kept + full.substr(end_of_seven, (end_of_eight - end_of_seven) / 2));
    json manifest = results::read_json_file(reference / "manifest.json");
    manifest["finished"] = nullptr;
    testing::write_text(dir / "manifest.json", manifest.dump(2));

    CHECK(results::read_jsonl(dir / "runs.jsonl").torn_tail);
    CHECK(results::read_jsonl(dir / "runs.jsonl").records.size() == 7);

    const RunnerOutcome resumed = run_into(e, dir, 1, true);
    CHECK(resumed.dropped_torn_line);
    CHECK(resumed.runs_done_before == 7);
    CHECK(resumed.runs_done_now == 11);
    const std::string after = read_text(dir / "runs.jsonl");
    CHECK(after.substr(0, kept.size()) == kept);  // the finished runs were not redone
    CHECK(count_lines(after) == 18);
    CHECK(csv_without_wall_time(read_text(dir / "runs.csv")) ==
          csv_without_wall_time(read_text(reference / "runs.csv")));
    CHECK(records_without_wall_time(dir) == records_without_wall_time(reference));
    CHECK(results::read_json_file(dir / "manifest.json")["started"] == manifest["started"]);
    CHECK(results::read_json_file(dir / "manifest.json")["finished"].is_string());
}

TEST_CASE("damage that is not a torn last line is an error, not a silent loss",
          "[experiments][runner]") {
    const Registry registry = testing::test_registry();
    const Experiment e = testing::parse_text(two_problems, registry);
    TemporaryDirectory tmp;
    const auto dir = tmp / "out";
    run_into(e, dir, 2);
    std::string text = read_text(dir / "runs.jsonl");
    text[text.find('\n') + 1] = '#';  // line 2 is no longer JSON
    testing::write_text(dir / "runs.jsonl", text);
    CHECK_THROWS_WITH(run_into(e, dir, 1, true),
                      Catch::Contains("line 2") && Catch::Contains("damaged"));
    CHECK_THROWS_WITH(results::read_results(dir), Catch::Contains("line 2"));
}

TEST_CASE("a failing run names itself, the finished runs stay on disk", "[experiments][runner]") {
    const Registry registry = testing::test_registry();
    const Experiment e = testing::parse_text(
        "runs: 2\ntermination: {iterations: 3}\n"
        "problems: [quadratic, faulty]\nalgorithms: [{name: pso, population: 4}]\n",
        registry);
    TemporaryDirectory tmp;
    CHECK_THROWS_WITH(
        run_into(e, tmp / "out", 1),
        Catch::Contains("faulty x pso") && Catch::Contains("the faulty problem failed"));
    CHECK(results::read_jsonl(tmp / "out" / "runs.jsonl").records.size() == 2);
}

TEST_CASE("without an output directory the runner only returns records", "[experiments][runner]") {
    const Registry registry = testing::test_registry();
    const Experiment e = testing::parse_text(two_problems, registry);
    RunnerOptions options;
    options.threads = 2;
    const auto records = run_experiment(e, registry, options);
    REQUIRE(records.size() == 18);
    for (std::size_t i = 0; i < records.size(); ++i)
        CHECK(records[i].spec.index == i);
}

TEST_CASE("metric: error on a problem without a known optimum fails before any run",
          "[experiments][runner]") {
    const Registry registry = testing::test_registry();
    const Experiment e = testing::parse_text(
        "runs: 1\ntermination: {iterations: 2}\nproblems: [quadratic]\n"
        "algorithms: [{name: pso, population: 4}]\nstatistics: {metric: error}\n",
        registry);
    TemporaryDirectory tmp;
    CHECK_THROWS_WITH(run_into(e, tmp / "out", 1), Catch::Contains("statistics.metric") &&
                                                       Catch::Contains("'quadratic'") &&
                                                       Catch::Contains("known optimum"));
    CHECK_FALSE(std::filesystem::exists(tmp / "out"));
}

TEST_CASE("a component's own error names the experiment file and entry, before any run",
          "[experiments][runner]") {
    const Registry registry = testing::test_registry();
    TemporaryDirectory tmp;
    const auto file = tmp / "bad-ga.yaml";
    testing::write_text(file,
                        "runs: 1\ntermination: {iterations: 2}\nproblems: [quadratic]\n"
                        "algorithms:\n  - {name: pso, population: 4}\n"
                        "  - {name: ga, population: 10, elites: 20}\n");
    const Experiment e = load_experiment(file, registry);
    CHECK_THROWS_WITH(run_into(e, tmp / "out", 1), Catch::Contains("bad-ga.yaml") &&
                                                       Catch::Contains("'algorithms[1]'") &&
                                                       Catch::Contains("elites (20)"));
    CHECK_FALSE(std::filesystem::exists(tmp / "out"));
}

TEST_CASE("check_experiment finds what the runner would, and writes nothing",
          "[experiments][runner]") {
    const Registry registry = testing::test_registry();
    TemporaryDirectory tmp;
    const auto good = tmp / "good.yaml";
    testing::write_text(good,
                        "runs: 2\ntermination: {iterations: 2}\nproblems: [quadratic]\n"
                        "algorithms: [{name: pso, population: 4}]\n");
    CHECK_NOTHROW(check_experiment(load_experiment(good, registry), registry));
    const auto bad = tmp / "bad-lshade.yaml";
    testing::write_text(bad,
                        "runs: 2\ntermination: {iterations: 2}\nproblems: [quadratic]\n"
                        "algorithms: [{name: lshade, initial_population: 5, min_population: 8}]\n");
    CHECK_THROWS_WITH(check_experiment(load_experiment(bad, registry), registry),
                      Catch::Contains("bad-lshade.yaml") && Catch::Contains("'algorithms[0]'") &&
                          Catch::Contains("min_population"));
    CHECK(std::distance(std::filesystem::directory_iterator(tmp.path()),
                        std::filesystem::directory_iterator()) == 2);
}
