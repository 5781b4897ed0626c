// The speed figures of issue 14 (docs/performance.md) as ratios, measured side by side in one
// program, so that a shared, noisy machine slows both sides of a ratio alike. Each benchmark is
// one full optimisation run (a Google Benchmark iteration); the table at the end divides the CPU
// times of the pairs:
//   - safe mode against reference mode, one SPSO run on christmas-ref's geometry (target <= 1.5);
//   - 600 small threats against 6, one SPSO run on synthetic terrain, safe mode (target <= 1.5);
//   - the same 600 threats as masts with tops against without (no target: the cost of tops);
//   - pagmo-pso and pagmo-pso-gen through the bridge against starling's pso, the same problem
//     (christmas-ref, spherical-chain) and budget (500 x 200) (target >= 5, when the pagmo plugin
//     is built).
// After the ratios it runs the `starling` executable of this build twice and prints each child's
// peak resident memory (the whole process, as a user sees it): a `starling plan` of
// christmas-ref (target < 100 MB) and one of a scenario with 5,000 small threats (target
// < 200 MB, and seconds). Then one SPSO run against 0.1.0, by tools/bench-vs-0.1.0.sh with this
// build's starling (when that script has built 0.1.0 in ../old-0.1.0, or STARLING_OLD names a
// 0.1.0 tree; target >= 3.5), and paper-table1 on two threads against one (target >= 1.85).
// Everything of issue 14 is printed by this one program.
//
//   build/release/bench/speed_ratios [--benchmark_repetitions=5]
//
// With repetitions, the ratios use the medians.

#include "child_runs.hpp"
#include "support/bench_data.hpp"

#include "starling/algorithms/register.hpp"
#include "starling/core/encodings/register.hpp"
#include "starling/core/registry.hpp"
#include "starling/core/solve.hpp"
#include "starling/path_planning/problem/uav_path_problem.hpp"
#if defined(STARLING_SPEED_WITH_PAGMO)
#include "starling/pagmo/register.hpp"
#endif

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <vector>

using namespace starling;
using namespace starling::path_planning;

namespace {

using bench::have_shared_dem;
using bench::source_scenario;

const Registry& registry() {
    static const Registry built = [] {
        Registry r;
        encodings::register_components(r);
        algorithms::register_components(r);
#if defined(STARLING_SPEED_WITH_PAGMO)
        pagmo_bridge::register_components(r);
#endif
        return r;
    }();
    return built;
}

// synthetic-1's terrain and endpoints with `count` threats of radius 20 m, placed from a fixed
// seed anywhere on the map but not within 300 m of start or goal; with tops, each is a mast
// 40-160 m tall. Written once per count.
std::filesystem::path threat_scenario(std::size_t count, bool with_tops = false) {
    const auto file =
        std::filesystem::temp_directory_path() /
        fmt::format("starling-speed-{}-{}.yaml", with_tops ? "masts" : "threats", count);
    std::ofstream out(file);
    out << "description: synthetic-1 with " << count << " small threats (bench/speed)\n"
        << "mode: safe\n"
        << "terrain: {type: synthetic, seed: 1, width: 5000, depth: 5000, resolution: 10}\n"
        << "start: [500, 500, 150]\ngoal: [4500, 4500, 150]\nnodes: 12\n"
        << "altitude: {min: 100, max: 200}\n"
        << "cost: {drone_size: 1, danger_distance: 50, ground_clearance: 10}\nthreats:\n";
    Random random(14);
    for (std::size_t placed = 0; placed < count;) {
        const double x = random.uniform(100.0, 4900.0), y = random.uniform(100.0, 4900.0);
        if (std::hypot(x - 500.0, y - 500.0) < 300.0 || std::hypot(x - 4500.0, y - 4500.0) < 300.0)
            continue;
        if (with_tops)
            out << fmt::format("  - {{x: {:.3f}, y: {:.3f}, radius: 20, height: {:.1f}}}\n", x, y,
                               random.uniform(40.0, 160.0));
        else
            out << fmt::format("  - {{x: {:.3f}, y: {:.3f}, radius: 20}}\n", x, y);
        ++placed;
    }
    return file;
}

// One run of `algorithm` (at the paper's 500 x 200, the public code's death penalty and uniform
// start) on a problem through the spherical-chain encoding, per benchmark iteration.
void one_run(benchmark::State& state, const AnyProblem& problem, const std::string& algorithm) {
    const Registry& r = registry();
    if (!r.find_algorithm(algorithm)) {
        state.SkipWithError(("algorithm " + algorithm + " is not built").c_str());
        return;
    }
    const AlgorithmEntry& entry = r.algorithm(algorithm);
    std::map<std::string, ParameterValue> given;
    given["population"] = std::int64_t(500);
    const AnyOptimizer optimizer =
        entry.make(resolve_parameters(entry.info, given, {"speed_ratios", algorithm}), r);
    const AnyEncoding encoding = make_encoding(r, "spherical-chain", problem);
    Termination termination;
    termination.iterations = 200;
    RunOptions options;
    options.settings.constraints.rule = ConstraintRule::death;
    options.settings.initialization = Initialization::uniform;
    std::uint64_t seed = 1, evaluations = 0;
    double cost = 0.0;
    for (auto _ : state) {
        const RunResult result =
            solve(problem, encoding, optimizer, termination, seed++, {}, options);
        evaluations += result.evaluations;
        cost += result.best_fitness;
    }
    state.SetItemsProcessed(std::int64_t(evaluations));
    state.counters["mean_cost"] = cost / double(state.iterations());
}

void christmas(benchmark::State& state, CostMode mode, const std::string& algorithm) {
    if (!have_shared_dem()) {
        state.SkipWithError("../shared/data/ChrismasTerrain.tif not found");
        return;
    }
    one_run(state, make_uav_path_problem(source_scenario("christmas-ref"), mode), algorithm);
}

void threats(benchmark::State& state) {
    const auto count = std::size_t(state.range(0));
    one_run(state, make_uav_path_problem(threat_scenario(count)), "pso");
}

void masts(benchmark::State& state) {
    const auto count = std::size_t(state.range(0));
    one_run(state, make_uav_path_problem(threat_scenario(count, true)), "pso");
}

// Collects each benchmark's CPU time per iteration (the median when repeated) for the ratios.
class RatioReporter : public benchmark::ConsoleReporter {
  public:
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& run : runs) {
            if (run.error_occurred) continue;
            const std::string name =
                run.run_name.function_name +
                (run.run_name.args.empty() ? std::string() : "/" + run.run_name.args);
            if (run.run_type == Run::RT_Aggregate) {
                if (run.aggregate_name == "median") medians_[name] = run.GetAdjustedCPUTime();
            } else {
                singles_[name] = run.GetAdjustedCPUTime();
            }
        }
    }

    void print_ratios() const {
        struct Ratio {
            std::string what, numerator, denominator, target;
        };
        const std::vector<Ratio> ratios{
            {"safe / reference mode, christmas-ref, spso", "christmas/safe_spso",
             "christmas/reference_spso", "<= 1.5"},
            {"600 / 6 threats, synthetic-1, pso, safe mode", "threats/600", "threats/6", "<= 1.5"},
            {"600 threats with tops / without", "masts/600", "threats/600", "none"},
            {"pagmo-pso / starling pso, christmas-ref", "christmas/reference_pagmo_pso",
             "christmas/reference_pso", ">= 5"},
            {"pagmo-pso-gen / starling pso, christmas-ref", "christmas/reference_pagmo_pso_gen",
             "christmas/reference_pso", ">= 5"},
        };
        std::cout << "\nratios of CPU time per run (" << (medians_.empty() ? "single" : "median")
                  << " measurements)\n";
        for (const Ratio& r : ratios) {
            const double a = time(r.numerator), b = time(r.denominator);
            if (a > 0.0 && b > 0.0)
                std::cout << fmt::format("  {:<48} {:7.2f}   (target {})\n", r.what, a / b,
                                         r.target);
            else
                std::cout << fmt::format("  {:<48}     n/a   (not measured)\n", r.what);
        }
    }

  private:
    double time(const std::string& name) const {
        const auto& source = medians_.empty() ? singles_ : medians_;
        const auto found = source.find(name);
        return found == source.end() ? 0.0 : found->second;
    }
    std::map<std::string, double> medians_, singles_;
};

// `starling plan SCENARIO`'s peak memory; exit code 3 is a plan whose best path is infeasible
// (the 5,000 threats and their danger distance cover much of the map): still a whole run.
std::optional<bench::ChildPeak> plan_peak(const std::filesystem::path& scenario) {
    const auto temporary = std::filesystem::temp_directory_path();
    const auto out = temporary / "starling-speed-plan";
    auto peak =
        bench::peak_of({STARLING_EXECUTABLE, "plan", scenario.string(), "--out", out.string()},
                       (temporary / "starling-speed-plan.time").string());
    std::filesystem::remove_all(out);
    if (!peak || (peak->exit_code != 0 && peak->exit_code != 3)) return std::nullopt;
    return peak;
}

void print_memory() {
    std::cout << "\npeak resident memory of `starling plan` (whole process, this build)\n";
    const auto line = [](const std::string& what, const std::optional<bench::ChildPeak>& peak,
                         const std::string& target) {
        if (peak)
            std::cout << fmt::format("  {:<48} {:7.1f} MB in {:.2f} s, {} path   (target {})\n",
                                     what, peak->megabytes, peak->seconds,
                                     peak->exit_code == 0 ? "a feasible" : "an infeasible", target);
        else
            std::cout << fmt::format("  {:<48}     n/a   (the plan failed)\n", what);
    };
    if (have_shared_dem())
        line("christmas-ref", plan_peak(source_scenario("christmas-ref")), "< 100 MB");
    else
        std::cout << "  christmas-ref: n/a (../shared/data/ChrismasTerrain.tif not found)\n";
    line("5,000 small threats, synthetic-1, safe mode", plan_peak(threat_scenario(5000)),
         "< 200 MB, seconds");
}

// One SPSO run on christmas-ref at the paper's settings, this build against 0.1.0: what
// tools/bench-vs-0.1.0.sh measures (3 repetitions), run with this build's starling, when that
// script has built 0.1.0 (or STARLING_OLD names a 0.1.0 tree). Its last line is the figure.
void print_against_0_1_0() {
    const char* tree = std::getenv("STARLING_OLD");
    const std::filesystem::path old_binary =
        std::filesystem::path(tree ? tree : STARLING_SOURCE_DIR "/../old-0.1.0") /
        "build/release/bin/starling";
    std::cout << "\none SPSO run, christmas-ref, 500 x 200, this build against 0.1.0 (4db663e)\n";
    if (!have_shared_dem()) {
        std::cout << "  n/a (../shared/data/ChrismasTerrain.tif not found)\n";
        return;
    }
    if (!std::filesystem::exists(old_binary)) {
        std::cout << fmt::format(
            "  n/a ({} not found: `bash tools/bench-vs-0.1.0.sh` builds it; "
            "STARLING_OLD names another 0.1.0 tree)\n",
            old_binary.string());
        return;
    }
    ::setenv("STARLING_NEW", STARLING_EXECUTABLE, 1);
    const auto printed = std::filesystem::temp_directory_path() / "starling-speed-vs-0.1.0.txt";
    const auto run = bench::run_child(
        {"/bin/bash", STARLING_SOURCE_DIR "/tools/bench-vs-0.1.0.sh", "3", "10"}, printed.string());
    std::ifstream in(printed);
    std::string line, last;
    while (std::getline(in, line))
        if (!line.empty()) last = line;
    std::filesystem::remove(printed);
    if (!run || run->exit_code != 0 || last.empty()) {
        std::cout << "  n/a (tools/bench-vs-0.1.0.sh failed)\n";
        return;
    }
    std::cout << last << "   (target >= 3.5: the speed-up)\n";
}

// paper-table1 (320 runs) on one thread and on two, wall time, one after the other.
void print_threads() {
    std::cout << "\nconfigs/experiments/paper-table1.yaml, 2 threads against 1 (wall time)\n";
    if (!have_shared_dem()) {
        std::cout << "  n/a (../shared/data/ChrismasTerrain.tif not found)\n";
        return;
    }
    const std::string config = STARLING_SOURCE_DIR "/configs/experiments/paper-table1.yaml";
    const auto out = (std::filesystem::temp_directory_path() / "starling-speed-threads").string();
    double wall[2] = {0.0, 0.0};
    for (const int threads : {1, 2}) {
        std::filesystem::remove_all(out);
        const auto run = bench::run_child({STARLING_EXECUTABLE, "run", config, "--out", out,
                                           "--threads", std::to_string(threads), "-q"});
        if (!run || run->exit_code != 0) {
            std::cout << "  n/a (the run failed)\n";
            return;
        }
        wall[threads - 1] = run->wall_seconds;
    }
    std::filesystem::remove_all(out);
    std::cout << fmt::format("  {:<48} {:7.2f}   (target >= 1.85; {:.1f} s against {:.1f} s)\n",
                             "1 thread / 2 threads", wall[0] / wall[1], wall[0], wall[1]);
}

}  // namespace

BENCHMARK_CAPTURE(christmas, reference_spso, CostMode::reference, "spso")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(christmas, safe_spso, CostMode::safe, "spso")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(christmas, reference_pso, CostMode::reference, "pso")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(christmas, reference_pagmo_pso, CostMode::reference, "pagmo-pso")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(christmas, reference_pagmo_pso_gen, CostMode::reference, "pagmo-pso-gen")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(threats)->Arg(6)->Arg(600)->Unit(benchmark::kMillisecond);
BENCHMARK(masts)->Arg(600)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.print_ratios();
    print_memory();
    print_against_0_1_0();
    print_threads();
    benchmark::Shutdown();
    return 0;
}
