#pragma once
// How far through its run an optimizer is, for parameter schedules (QPSO's contraction-expansion
// coefficient, L-SHADE's population size). Internal to algorithms/.
//
// The length comes from the run's termination, counted from the end of the initial population:
// the evaluation budget and the iteration limit both apply and whichever is nearer its end sets
// the fraction. A run limited only by time or by a target has no known length; the schedule then
// assumes a budget of `fallback_evaluations` (each optimizer documents its choice) and stays at
// its final value once that is spent.

#include "starling/core/run.hpp"

#include <algorithm>
#include <cstdint>

namespace starling::algorithms::detail {

class RunLength {
  public:
    // Call once the initial population has been evaluated.
    RunLength(const Run& run, std::uint64_t fallback_evaluations)
        : start_evaluations_(run.evaluations()), iterations_(run.termination().iterations) {
        const auto& budget = run.termination().evaluations;
        if (budget)
            evaluations_ = *budget;
        else if (!iterations_)
            evaluations_ = start_evaluations_ + fallback_evaluations;
    }

    // In [0, 1]: 0 at the first generation, 1 once the run's length is used up.
    double fraction(const Run& run) const {
        double f = 0.0;
        if (evaluations_ && *evaluations_ > start_evaluations_)
            f = double(run.evaluations() - start_evaluations_) /
                double(*evaluations_ - start_evaluations_);
        else if (evaluations_)
            f = 1.0;
        if (iterations_)
            f = std::max(f, *iterations_ ? double(run.iteration()) / double(*iterations_) : 1.0);
        return std::clamp(f, 0.0, 1.0);
    }

  private:
    std::uint64_t start_evaluations_;
    std::optional<std::uint64_t> evaluations_;
    std::optional<std::uint64_t> iterations_;
};

}  // namespace starling::algorithms::detail
