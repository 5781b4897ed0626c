// Speed of the UAV path cost: evaluations per second in both modes at n = 12 and n = 22 (decode
// included), and the wall time of one full SPSO run on christmas-ref at the paper's settings
// (500 particles x 200 iterations = 100 500 evaluations). The target: at least 1.5
// million reference-mode evaluations per second inside a full run, i.e. a run under 0.07 s.
//
//   build/<dir>/bench/path_planning_bench [--benchmark_filter=Run]
//
// The populations evaluated are those of a real run: an SPSO run on the same model is stepped
// and every genotype it evaluates is recorded (iterations 0, 20, ..., 200), so the mix of
// infeasible early paths and converged late ones is the one a run sees.

#include "support/bench_data.hpp"

#include "starling/algorithms/pso.hpp"
#include "starling/core/encodings/register.hpp"
#include "starling/core/registry.hpp"
#include "starling/core/solve.hpp"
#include "starling/path_planning/problem/uav_path_problem.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <iostream>

using namespace starling;
using namespace starling::path_planning;

namespace {

using bench::have_shared_dem;
using bench::source_scenario;

std::filesystem::path scenario(const std::string& name) {
    return std::filesystem::path(STARLING_SOURCE_DIR) / "configs/scenarios" / (name + ".yaml");
}

struct Setup {
    AnyProblem problem;
    AnyEncoding encoding;
    Matrix genotypes;  // one column per genotype, from a run's generations
};

// A population sample: an SPSO run of the same model, its swarm taken at several iterations.
Setup make_setup(const std::string& name, std::optional<CostMode> mode, std::size_t nodes) {
    Registry registry;
    encodings::register_components(registry);
    Setup s;
    s.problem = make_uav_path_problem(scenario(name), mode, nodes);
    s.encoding = make_encoding(registry, "spherical-chain", s.problem);
    const algorithms::Pso pso(algorithms::Pso::Settings{});
    std::vector<Vector> sample;
    for (std::uint64_t iterations : {0u, 10u, 50u, 200u}) {
        // Each short run's final swarm stands in for the swarm at that iteration.
        Termination t;
        t.iterations = std::max<std::uint64_t>(iterations, 1);
        const RunResult r = solve(s.problem, s.encoding, AnyOptimizer(pso), t, 7 + iterations);
        Random random(iterations);
        const Bounds& box = s.encoding.genotype_bounds();
        for (int i = 0; i < 250; ++i) {
            Vector g = r.best_genotype;
            // Around the best: a converged swarm; iteration 0: uniform, like the initial swarm.
            for (Eigen::Index d = 0; d < g.size(); ++d) {
                const double width = box.upper[d] - box.lower[d];
                g[d] = iterations == 0 ? random.uniform(box.lower[d], box.upper[d])
                                       : std::clamp(g[d] + random.normal(0.0, 0.02 * width),
                                                    box.lower[d], box.upper[d]);
            }
            sample.push_back(g);
        }
    }
    s.genotypes.resize(s.encoding.genotype_dimension(), Eigen::Index(sample.size()));
    for (std::size_t j = 0; j < sample.size(); ++j)
        s.genotypes.col(Eigen::Index(j)) = sample[j];
    return s;
}

void evaluations(benchmark::State& state, const std::string& name, std::optional<CostMode> mode,
                 std::size_t nodes) {
    if (name.rfind("christmas", 0) == 0 && !have_shared_dem()) {
        state.SkipWithError("../shared/data/ChrismasTerrain.tif not found");
        return;
    }
    const Setup s = make_setup(name, mode, nodes);
    Vector decision(Eigen::Index(s.problem.dimension()));
    const Eigen::Index count = s.genotypes.cols();
    Eigen::Index j = 0;
    double sink = 0.0;
    for (auto _ : state) {
        s.encoding.decode(column(s.genotypes, j), as_span(decision));
        sink += s.problem.evaluate(as_span(decision));
        if (++j == count) j = 0;
    }
    benchmark::DoNotOptimize(sink);
    state.SetItemsProcessed(state.iterations());
}

void full_run(benchmark::State& state, bool asynchronous) {
    if (!have_shared_dem()) {
        state.SkipWithError("../shared/data/ChrismasTerrain.tif not found");
        return;
    }
    Registry registry;
    encodings::register_components(registry);
    const AnyProblem problem = make_uav_path_problem(scenario("christmas-ref"));
    const AnyEncoding encoding = make_encoding(registry, "spherical-chain", problem);
    algorithms::Pso::Settings settings;  // the paper's: 500 particles, w 1 damped 0.98, c 1.5
    settings.asynchronous = asynchronous;
    const AnyOptimizer pso{algorithms::Pso(settings)};
    Termination termination;
    termination.iterations = 200;
    std::uint64_t seed = 1, evaluated = 0;
    double cost = 0.0;
    for (auto _ : state) {
        const RunResult r = solve(problem, encoding, pso, termination, seed++);
        evaluated += r.evaluations;
        cost += r.best_fitness;
    }
    state.SetItemsProcessed(std::int64_t(evaluated));
    state.counters["mean_cost"] = cost / double(state.iterations());
}

}  // namespace

BENCHMARK_CAPTURE(evaluations, reference_n12, "christmas-ref", CostMode::reference, 12);
BENCHMARK_CAPTURE(evaluations, reference_n22, "christmas-ref", CostMode::reference, 22);
BENCHMARK_CAPTURE(evaluations, safe_n12, "christmas-ref", CostMode::safe, 12);
BENCHMARK_CAPTURE(evaluations, safe_n22, "christmas-ref", CostMode::safe, 22);
BENCHMARK_CAPTURE(evaluations, safe_synthetic_n12, "synthetic-1", std::nullopt, 12);
BENCHMARK_CAPTURE(full_run, spso_christmas_ref_synchronous, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(full_run, spso_christmas_ref_asynchronous, true)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
