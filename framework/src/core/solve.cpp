#include "starling/core/solve.hpp"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <iostream>

namespace starling {

RunResult solve(const AnyProblem& problem, const AnyEncoding& encoding,
                const AnyOptimizer& optimizer, const Termination& termination, std::uint64_t seed,
                std::vector<Observer*> observers, RunOptions options,
                const std::string& algorithm_label, std::size_t trace_every) {
    TraceRecorder trace(trace_every);
    observers.insert(observers.begin(), &trace);
    const auto start = std::chrono::steady_clock::now();
    Run run(problem, encoding, termination, seed, observers, options);
    RunInfo info{problem.name(),
                 algorithm_label.empty() ? optimizer.name() : algorithm_label,
                 encoding.name(),
                 seed,
                 encoding.genotype_dimension(),
                 termination};
    run.notify_begin(info);
    optimizer.optimize(run);
    run.should_stop();  // settles the stop reason when the optimizer ended on its own
    if (run.fell_back_to_cost()) {
        static std::atomic<bool> said{false};
        if (!said.exchange(true))
            std::cerr << fmt::format(
                "starling: note: problem '{}' measures no constraint violation, so under "
                "constraints: {} its infeasible (+inf) solutions compare by cost alone\n",
                problem.name(), to_string(options.settings.constraints.rule));
    }

    RunResult result;
    result.best_fitness = run.best_fitness();
    result.best_genotype = run.best_genotype();
    result.best_decision.resize(Eigen::Index(problem.dimension()));
    encoding.decode(as_span(result.best_genotype), as_span(result.best_decision));
    result.evaluation = problem.terms(as_span(result.best_decision));
    result.solution = problem.describe_solution(as_span(result.best_decision));
    result.evaluations = run.evaluations();
    result.iterations = run.iteration();
    result.stop_reason = run.stop_reason();
    result.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.trace = trace.take();
    for (Observer* o : observers)
        o->on_end(result);
    return result;
}

}  // namespace starling
