// What the pagmo bridge costs (issue 14, item 2: at most 10 % over a UDP written directly
// against pagmo's API). The same pagmo algorithm, settings, problem and budget, two ways:
//   - through the bridge: `pagmo-pso` (or `pagmo-pso-gen`) as a starling optimizer, one run of
//     solve() (every evaluation goes through the starling Run: budget, best-so-far, trace);
//   - directly: pagmo::pso (pso_gen) evolving a pagmo::population of a hand-written UDP, the
//     few lines a pagmo user would write: decode the spherical-chain genotype, return the UAV
//     cost.
// The problem is christmas-ref (the public code's model, reference mode) seen through the
// spherical-chain encoding, 500 particles x 200 generations, the bridge's default settings of
// pagmo's pso, and the seeds the bridge draws: both sides make the same search (their
// mean_best counters agree). Google Benchmark times each whole run; the table at the end
// divides the CPU time per evaluation of the two (medians with repetitions).
//
//   build/release/bench/pagmo_bridge_overhead [--benchmark_repetitions=5]

#include "support/bench_data.hpp"

#include "starling/pagmo/isa_guard.hpp"

#include "starling/core/encodings/register.hpp"
#include "starling/core/random.hpp"
#include "starling/core/registry.hpp"
#include "starling/core/solve.hpp"
#include "starling/pagmo/register.hpp"
#include "starling/path_planning/problem/uav_path_problem.hpp"

#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

using namespace starling;

namespace {

using bench::have_shared_dem;
using bench::source_scenario;

constexpr unsigned particles = 500;
constexpr unsigned generations = 200;

const Registry& registry() {
    static const Registry built = [] {
        Registry r;
        encodings::register_components(r);
        pagmo_bridge::register_components(r);
        return r;
    }();
    return built;
}

const AnyProblem& christmas_ref() {
    static const AnyProblem problem = path_planning::make_uav_path_problem(
        source_scenario("christmas-ref"), path_planning::CostMode::reference);
    return problem;
}

// The UDP a pagmo user would write for this problem: nothing but the decode and the cost.
class HandWrittenUdp {
  public:
    HandWrittenUdp() = default;
    HandWrittenUdp(AnyProblem problem, AnyEncoding encoding)
        : problem_(std::move(problem)),
          encoding_(std::move(encoding)),
          decision_(problem_.dimension()) {}

    pagmo::vector_double fitness(const pagmo::vector_double& genotype) const {
        encoding_.decode(genotype, decision_);
        return {problem_.evaluate(decision_)};
    }
    std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
        const Bounds& box = encoding_.genotype_bounds();
        return {pagmo::vector_double(box.lower.data(), box.lower.data() + box.lower.size()),
                pagmo::vector_double(box.upper.data(), box.upper.data() + box.upper.size())};
    }

  private:
    AnyProblem problem_;
    AnyEncoding encoding_;
    mutable std::vector<double> decision_;
};

// The bridge's default settings of pagmo's pso and pso_gen (plugins/pagmo/src/catalogue/
// swarms.cpp): constriction variant 5, lbest ring of 4, omega 0.7298, eta 2.05, max_vel 0.5.
template <class Pso>
pagmo::algorithm make_pagmo_pso(unsigned seed) {
    return pagmo::algorithm(Pso(generations, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, true, seed));
}

template <class Pso>
void direct(benchmark::State& state) {
    if (!have_shared_dem()) {
        state.SkipWithError("../shared/data/ChrismasTerrain.tif not found");
        return;
    }
    const AnyEncoding encoding = make_encoding(registry(), "spherical-chain", christmas_ref());
    const pagmo::problem problem{HandWrittenUdp(christmas_ref(), encoding)};
    std::uint64_t seed = 1, evaluations = 0;
    double best = 0.0;
    for (auto _ : state) {
        // The seeds the bridge draws from a run's random source (pagmo_optimizer.cpp: the
        // population's, then the algorithm's), so that both sides make the same search and
        // evaluate the same genotypes: the difference is the bridge.
        Random random(seed++);
        const auto population_seed = unsigned(random.next_u64() >> 32);
        const auto algorithm_seed = unsigned(random.next_u64() >> 32);
        pagmo::population population(problem, particles, population_seed);
        population = make_pagmo_pso<Pso>(algorithm_seed).evolve(population);
        evaluations = population.get_problem().get_fevals();
        best += population.champion_f()[0];
    }
    state.counters["evaluations_per_run"] = double(evaluations);
    state.counters["mean_best"] = best / double(state.iterations());
}

void bridge(benchmark::State& state, const std::string& algorithm) {
    if (!have_shared_dem()) {
        state.SkipWithError("../shared/data/ChrismasTerrain.tif not found");
        return;
    }
    const Registry& r = registry();
    const AlgorithmEntry& entry = r.algorithm(algorithm);
    std::map<std::string, ParameterValue> given;
    given["population"] = std::int64_t(particles);
    const AnyOptimizer optimizer =
        entry.make(resolve_parameters(entry.info, given, {"bridge_overhead", algorithm}), r);
    const AnyEncoding encoding = make_encoding(r, "spherical-chain", christmas_ref());
    Termination termination;
    termination.iterations = generations;
    RunOptions options;
    options.settings.constraints.rule = ConstraintRule::death;  // the hand-written UDP's +inf
    options.settings.initialization = Initialization::uniform;  // pagmo's own population
    std::uint64_t seed = 1, evaluations = 0;
    double best = 0.0;
    for (auto _ : state) {
        const RunResult result =
            solve(christmas_ref(), encoding, optimizer, termination, seed++, {}, options);
        evaluations = result.evaluations;
        best += result.best_fitness;
    }
    state.counters["evaluations_per_run"] = double(evaluations);
    state.counters["mean_best"] = best / double(state.iterations());
}

// CPU time per evaluation of each benchmark (the median when repeated).
class OverheadReporter : public benchmark::ConsoleReporter {
  public:
    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& run : runs) {
            if (run.error_occurred) continue;
            const auto found = run.counters.find("evaluations_per_run");
            if (found == run.counters.end() || !(found->second.value > 0.0)) continue;
            const double per_evaluation = run.GetAdjustedCPUTime() /
                                          benchmark::GetTimeUnitMultiplier(run.time_unit) /
                                          found->second.value;  // seconds
            const std::string name = run.run_name.function_name;
            if (run.run_type == Run::RT_Aggregate) {
                if (run.aggregate_name == "median") medians_[name] = per_evaluation;
            } else {
                singles_[name] = per_evaluation;
            }
        }
    }

    void print_ratios() const {
        const auto& source = medians_.empty() ? singles_ : medians_;
        std::cout << "\nthe bridge against a hand-written UDP, CPU time per evaluation ("
                  << (medians_.empty() ? "single" : "median") << " measurements)\n";
        for (const auto& [what, through, hand] :
             {std::tuple{"pagmo pso", "bridge/pagmo_pso", "direct<pagmo::pso>"},
              std::tuple{"pagmo pso_gen", "bridge/pagmo_pso_gen", "direct<pagmo::pso_gen>"}}) {
            const auto a = source.find(through), b = source.find(hand);
            if (a == source.end() || b == source.end())
                std::cout << fmt::format("  {:<14}     n/a   (not measured)\n", what);
            else
                std::cout << fmt::format(
                    "  {:<14} {:6.1f} %  overhead ({:.3f} against {:.3f} microseconds; target "
                    "<= 10 %)\n",
                    what, 100.0 * (a->second / b->second - 1.0), a->second * 1e6, b->second * 1e6);
        }
    }

  private:
    std::map<std::string, double> medians_, singles_;
};

}  // namespace

BENCHMARK_CAPTURE(bridge, pagmo_pso, "pagmo-pso")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(direct, pagmo::pso)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(bridge, pagmo_pso_gen, "pagmo-pso-gen")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(direct, pagmo::pso_gen)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    OverheadReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    reporter.print_ratios();
    benchmark::Shutdown();
    return 0;
}
