#pragma once
// Observers watch a run. Hooks are optional (the defaults do nothing) and are called once per
// iteration, never per evaluation, so an observer costs nothing measurable. Any on_iteration may
// ask the run to stop.

#include "starling/termination.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace starling {

struct RunInfo {
    std::string problem;
    std::string algorithm;
    std::string encoding;
    std::uint64_t seed = 0;
    std::size_t genotype_dimension = 0;
    Termination termination;
};

// The state at the end of an iteration (iteration 0 is the initial population).
struct Progress {
    std::uint64_t iteration = 0;
    std::uint64_t evaluations = 0;
    double best_fitness = 0.0;  // +inf while the best so far is infeasible
    double elapsed_seconds = 0.0;
    double best_violation = 0.0;  // the best so far's constraint violation (0 when feasible)
};

struct TracePoint {
    std::uint64_t iteration = 0;
    std::uint64_t evaluations = 0;
    double best_fitness = 0.0;
    double best_violation = 0.0;
};

struct RunResult;

enum class Verdict { proceed, stop };

class Observer {
  public:
    virtual ~Observer() = default;
    virtual void on_begin(const RunInfo&) {}
    virtual Verdict on_iteration(const Progress&) { return Verdict::proceed; }
    virtual void on_end(const RunResult&) {}
};

// Records best-so-far at every iteration with the evaluation count at that point.
class TraceRecorder final : public Observer {
  public:
    Verdict on_iteration(const Progress& p) override {
        trace_.push_back({p.iteration, p.evaluations, p.best_fitness, p.best_violation});
        return Verdict::proceed;
    }
    const std::vector<TracePoint>& trace() const { return trace_; }
    std::vector<TracePoint> take() { return std::move(trace_); }

  private:
    std::vector<TracePoint> trace_;
};

}  // namespace starling
