#pragma once
// Observers watch a run. Hooks are optional (the defaults do nothing) and are called once per
// iteration, never per evaluation, so an observer costs nothing measurable. Any on_iteration may
// ask the run to stop.

#include "starling/core/memory_limits.hpp"
#include "starling/core/termination.hpp"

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

// Records best-so-far with the evaluation count at iteration 0, every `every`-th iteration and
// the last. It never holds more than `capacity` points: when full, it keeps every other one and
// doubles its stride, so a run of any length has a bounded trace.
class TraceRecorder final : public Observer {
  public:
    explicit TraceRecorder(std::size_t every = 1, std::size_t capacity = max_trace_points)
        : every_(every == 0 ? 1 : every), capacity_(capacity < 2 ? 2 : capacity) {}
    Verdict on_iteration(const Progress& p) override {
        const TracePoint point{p.iteration, p.evaluations, p.best_fitness, p.best_violation};
        if (p.iteration % every_ == 0 && trace_.size() >= capacity_) thin();
        if (p.iteration % every_ == 0) {
            trace_.push_back(point);
            has_last_ = false;
        } else {
            last_ = point;
            has_last_ = true;
        }
        return Verdict::proceed;
    }
    std::uint64_t stride() const { return every_; }
    std::vector<TracePoint> take() {
        if (has_last_) trace_.push_back(last_);
        has_last_ = false;
        return std::move(trace_);
    }

  private:
    void thin() {
        every_ *= 2;
        std::size_t kept = 0;
        for (const TracePoint& q : trace_)
            if (q.iteration % every_ == 0) trace_[kept++] = q;
        trace_.resize(kept);
    }
    std::uint64_t every_;
    std::size_t capacity_;
    std::vector<TracePoint> trace_;
    TracePoint last_;
    bool has_last_ = false;
};

}  // namespace starling
