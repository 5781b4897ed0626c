#pragma once
// One run, end to end: optimizer x encoding x problem, from a seed to a result.

#include "starling/core/observer.hpp"
#include "starling/core/optimizer.hpp"
#include "starling/core/run.hpp"

#include <nlohmann/json.hpp>

#include <vector>

namespace starling {

struct RunResult {
    double best_fitness = 0.0;
    Vector best_genotype;
    Vector best_decision;     // the best genotype decoded
    Evaluation evaluation;    // its terms and feasibility
    nlohmann::json solution;  // the problem's own description of it (waypoints for a path)
    std::uint64_t evaluations = 0;
    std::uint64_t iterations = 0;
    StopReason stop_reason = StopReason::none;
    double wall_seconds = 0.0;
    std::vector<TracePoint> trace;  // best-so-far, thinned as solve() says
};

// Runs `optimizer` on `problem` seen through `encoding` until `termination`. The problem object
// must not be used by another thread meanwhile (see problem.hpp). The trace is always recorded:
// iteration 0, every trace_every-th and the last, at most max_trace_points (TraceRecorder).
RunResult solve(const AnyProblem& problem, const AnyEncoding& encoding,
                const AnyOptimizer& optimizer, const Termination& termination, std::uint64_t seed,
                std::vector<Observer*> observers = {}, RunOptions options = {},
                const std::string& algorithm_label = "", std::size_t trace_every = 1);

}  // namespace starling
