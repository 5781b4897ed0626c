// Results on a machine with narrower vector units and without FMA: the same bits
// (docs/performance.md, "The same numbers on other machines").
//
// Three things choose code by processor: starling's sines, cosines and arc tangents
// (vector_math.hpp, STARLING_VECTOR_WIDTH picks the width), the loops compiled for AVX2 and
// AVX-512 (vector_versions.hpp: the PSO update, DE's crossover; the same variable picks their
// baseline copies) and glibc's libm, which picks variants
// with or without fused multiply-adds (GLIBC_TUNABLES=glibc.cpu.hwcaps=-FMA,... makes it pick
// the ones a processor without them runs). With all three at their narrowest this machine computes
// what an x86-64 machine of 2003 would, and an experiment must give the same bytes.

#include "path_planning_support.hpp"
#include "shared_data.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <sstream>
#include <tuple>

using namespace starling;
using starling::testing::Outcome;
using starling::testing::run_starling;

namespace {

constexpr const char* narrowest_machine =
    "STARLING_VECTOR_WIDTH=sse2 "
    "GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX512F,-AVX2,-FMA,-FMA4,-AVX";

// Every record of runs.jsonl but its wall time, by (problem, algorithm, run).
std::map<std::tuple<std::string, std::string, int>, nlohmann::json> runs_of(
    const std::filesystem::path& dir) {
    std::map<std::tuple<std::string, std::string, int>, nlohmann::json> runs;
    std::istringstream lines(testing::slurp(dir / "runs.jsonl"));
    for (std::string line; std::getline(lines, line);) {
        if (line.empty()) continue;
        nlohmann::json record = nlohmann::json::parse(line);
        record.erase("wall_seconds");
        runs[{record.at("problem"), record.at("algorithm"), record.at("run").get<int>()}] = record;
    }
    return runs;
}

}  // namespace

TEST_CASE("an experiment gives the same bits with the narrowest vector units and libm",
          "[path_planning][commands]") {
    const bool have_dem = !testing::require_shared_file("data/ChrismasTerrain.tif").empty();
    testing::TemporaryFolder folder;
    const auto config = folder.path() / "machines.yaml";
    std::ofstream(config)
        << "name: machines\nseed: 5\nruns: 2\n"
           "termination: {evaluations: 4000}\nproblems:\n"
           "  - {name: uav-path, scenario: "
        << testing::source_path("configs/scenarios/synthetic-1.yaml").string() << "}\n"
        << (have_dem
                ? "  - {name: uav-path, scenario: " +
                      testing::source_path("configs/scenarios/christmas-ref.yaml").string() + "}\n"
                : "")
        << "  - {name: rastrigin, dimension: 10, shift: random}\n"
           "  - {name: ackley, dimension: 10, shift: random}\n"
           "algorithms:\n"
           "  - {name: spso, population: 40}\n"
           "  - {name: pso, population: 40}\n"
           "  - {name: theta-pso, population: 40}\n"
           "  - {name: qpso, population: 40}\n"
           "  - {name: ga, population: 40}\n"
           "  - {name: de, population: 40}\n"
           "  - {name: abc, population: 20}\n"
           "  - {name: cmaes}\n";
    const std::string run = "run '" + config.string() + "' -q --threads 1 --out '";
    const Outcome here = run_starling(run + (folder.path() / "here").string() + "'", folder);
    INFO(here.err);
    REQUIRE(here.status == 0);
    const Outcome narrow =
        run_starling(run + (folder.path() / "narrow").string() + "'", folder, narrowest_machine);
    INFO(narrow.err);
    REQUIRE(narrow.status == 0);

    const auto a = runs_of(folder.path() / "here");
    const auto b = runs_of(folder.path() / "narrow");
    REQUIRE(a.size() == (have_dem ? 64u : 48u));  // 3 or 4 problems x 8 algorithms x 2 runs
    REQUIRE(b.size() == a.size());
    for (const auto& [key, record] : a) {
        INFO(std::get<0>(key) << " / " << std::get<1>(key) << " run " << std::get<2>(key));
        CHECK(record == b.at(key));
    }
    // The narrow machine really was emulated: starling says which width it used.
    const Outcome version = run_starling("--version", folder, narrowest_machine);
    CHECK(version.out.find("vector sincos: sse2") != std::string::npos);
    // And the loops compiled for several instruction sets ran their baseline copies
    // (core/vector_versions.hpp), against this machine's widest.
    CHECK(version.out.find("vector loops: baseline") != std::string::npos);
}
