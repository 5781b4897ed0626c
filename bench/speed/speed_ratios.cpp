// The speed figures of issue 14 (docs/performance.md) as ratios, measured side by side in one
// program, so that a shared, noisy machine slows both sides of a ratio alike. Each benchmark is
// one full optimisation run (a Google Benchmark iteration); the table at the end divides the CPU
// times of the pairs:
//   - safe mode against reference mode, one SPSO run on christmas-ref's geometry (target <= 1.5);
//   - 600 small threats against 6, one SPSO run on synthetic terrain, safe mode (target <= 1.5);
//   - pagmo-pso and pagmo-pso-gen through the bridge against starling's pso, the same problem
//     (christmas-ref, spherical-chain) and budget (500 x 200) (target >= 5, when the pagmo plugin
//     is built).
// The comparison with 0.1.0 is a separate program run side by side: tools/bench-vs-0.1.0.sh.
//
//   build/release/bench/speed_ratios [--benchmark_repetitions=5]
//
// With repetitions, the ratios use the medians.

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
// seed anywhere on the map but not within 300 m of start or goal. Written once per count.
std::filesystem::path threat_scenario(std::size_t count) {
    const auto file = std::filesystem::temp_directory_path() /
                      fmt::format("starling-speed-threats-{}.yaml", count);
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

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    RatioReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.print_ratios();
    benchmark::Shutdown();
    return 0;
}
