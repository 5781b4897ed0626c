#pragma once
// An experiment's run matrix with its components built, and the pool of threads that works
// through runs of it. The one-machine runner (runner.cpp) and the MPI runner (framework/mpi)
// both run their runs through these, so a run's numbers and its runs.jsonl line are the same
// whichever of them, and however many threads or ranks, ran it.

#include "starling/core/solve.hpp"
#include "starling/experiment/experiment.hpp"

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace starling {

class RunMatrix {
  public:
    // Builds every problem, algorithm and encoding once, and checks what needs them together
    // (metric: error needs known optima). Throws a ConfigError naming the experiment file and
    // the entry at fault.
    RunMatrix(const Experiment& experiment, const Registry& registry);

    const Experiment& experiment() const { return experiment_; }
    const std::vector<RunSpec>& specs() const { return specs_; }
    const AnyProblem& prototype(std::size_t problem) const { return problems_.at(problem); }

    // A thread's own copies of the problems, made on first use.
    using ProblemCopies = std::vector<std::optional<AnyProblem>>;
    // Runs one run on the calling thread, on its copies of the problems; observer (when given)
    // watches it as well as the trace recorder.
    RunResult run(const RunSpec& spec, ProblemCopies& copies, Observer* observer = nullptr) const;
    // The run's runs.jsonl line, its newline included.
    std::string record_line(const RunSpec& spec, const RunResult& result) const;
    // "run 12 (christmas-2 x spso, run 2, seed 123)"
    std::string describe(const RunSpec& spec) const;

  private:
    const Experiment& experiment_;
    const Registry& registry_;
    std::vector<RunSpec> specs_;
    std::vector<AnyProblem> problems_;
    std::vector<AnyOptimizer> optimizers_;
};

// What a pool of run threads is given.
struct RunPool {
    // The next run to do, or nothing when there is none left. Called by several threads at once.
    std::function<std::optional<RunSpec>()> next;
    // A finished run (its line is empty unless with_lines). Calls are serialised.
    std::function<void(const RunSpec&, RunResult&&, std::string&& line)> finished;
    // A run that threw, with what it threw. Calls are serialised; after the first one no thread
    // starts another run (those in progress finish and are delivered).
    std::function<void(const RunSpec&, const std::string& what)> failed;
    bool with_lines = true;  // make each run's runs.jsonl line (outside the serialised calls)
    // When set (to a signal number, say) from elsewhere: no new run starts, and runs in progress
    // are abandoned at their next iteration, neither finished nor failed (--resume redoes them).
    const std::atomic<int>* interrupt = nullptr;
};

// Runs what pool.next hands out on `threads` threads (the calling one when threads is 1) until
// it hands out nothing, a run fails or pool.interrupt is set. Returns whether a run failed. A
// run that runs out of memory (std::bad_alloc) fails with a message saying so.
bool run_pool(const RunMatrix& matrix, std::size_t threads, const RunPool& pool);

}  // namespace starling
