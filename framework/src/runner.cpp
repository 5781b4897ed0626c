#include "starling/runner.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace starling {

std::vector<RunRecord> run_experiment(const Experiment& experiment, const Registry& registry,
                                      const RunnerOptions& options) {
    const ProblemContext context = problem_context(experiment);
    std::vector<AnyProblem> problems;
    for (const auto& p : experiment.problems) problems.push_back(make_problem(registry, p, context));
    std::vector<AnyOptimizer> optimizers;
    for (const auto& a : experiment.algorithms) optimizers.push_back(make_optimizer(registry, a));

    std::vector<RunRecord> records;
    const auto specs = expand_runs(experiment);
    for (const RunSpec& spec : specs) {
        const AlgorithmSetup& algorithm = experiment.algorithms[spec.algorithm];
        const AnyProblem& problem = problems[spec.problem];
        const AnyEncoding encoding =
            make_encoding(registry, algorithm.encoding, algorithm.encoding_parameters, problem);
        RunRecord record{spec, experiment.problems[spec.problem].label, algorithm.label,
                         solve(problem, encoding, optimizers[spec.algorithm],
                               algorithm.termination, spec.seed, {}, {}, algorithm.label)};
        if (options.log)
            fmt::print(*options.log, "[{}/{}] {} {} run {}: best {:.10g} ({} evaluations, {:.3f} s)\n",
                       spec.index + 1, specs.size(), record.problem, record.algorithm, spec.run,
                       record.result.best_fitness, record.result.evaluations,
                       record.result.wall_seconds);
        records.push_back(std::move(record));
    }
    if (options.output_directory) {
        std::filesystem::create_directories(*options.output_directory);
        std::ofstream csv(*options.output_directory / "runs.csv");
        csv << "index,problem,algorithm,run,seed,best_fitness,feasible,evaluations,iterations,wall_seconds\n";
        for (const auto& r : records)
            fmt::print(csv, "{},{},{},{},{},{:.17g},{},{},{},{:.6f}\n", r.spec.index, r.problem,
                       r.algorithm, r.spec.run, r.spec.seed, r.result.best_fitness,
                       r.result.evaluation.feasible, r.result.evaluations, r.result.iterations,
                       r.result.wall_seconds);
    }
    return records;
}

void print_summary(std::ostream& out, const Experiment& experiment,
                   const std::vector<RunRecord>& records) {
    fmt::print(out, "\n{:<24} {:<16} {:>14} {:>12} {:>14} {:>14} {:>5}\n", "problem", "algorithm",
               "mean", "std", "median", "min", "runs");
    for (std::size_t p = 0; p < experiment.problems.size(); ++p) {
        for (std::size_t a = 0; a < experiment.algorithms.size(); ++a) {
            std::vector<double> v;
            for (const auto& r : records)
                if (r.spec.problem == p && r.spec.algorithm == a) v.push_back(r.result.best_fitness);
            if (v.empty()) continue;
            std::sort(v.begin(), v.end());
            double mean = 0;
            for (double x : v) mean += x;
            mean /= double(v.size());
            double var = 0;
            for (double x : v) var += (x - mean) * (x - mean);
            const double sd = v.size() > 1 ? std::sqrt(var / double(v.size() - 1)) : 0.0;
            const double median = v.size() % 2 ? v[v.size() / 2]
                                                : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
            fmt::print(out, "{:<24} {:<16} {:>14.6g} {:>12.4g} {:>14.6g} {:>14.6g} {:>5}\n",
                       experiment.problems[p].label, experiment.algorithms[a].label, mean, sd,
                       median, v.front(), v.size());
        }
    }
}

}  // namespace starling
