#pragma once
// A Run is what an optimizer works against: the problem seen through an encoding (so the
// optimizer sees only a genotype box and a fitness), a random source, the termination rule and
// the observers. It counts evaluations exactly, keeps the best genotype ever evaluated, and
// never lets an evaluation past the budget happen.
//
// An optimizer's loop is:
//   evaluate the initial population          run.evaluate(G, f)
//   run.end_initialization();
//   while (!run.should_stop()) { ...; run.evaluate(G, f); ...; run.end_iteration(); }

#include "starling/encoding.hpp"
#include "starling/observer.hpp"
#include "starling/problem.hpp"
#include "starling/random.hpp"
#include "starling/termination.hpp"

#include <chrono>
#include <span>
#include <vector>

namespace starling {

struct RunOptions {
    // Throw if an optimizer asks for a genotype outside the genotype box (tests turn this on).
    bool check_bounds = false;
};

class Run {
  public:
    Run(const AnyProblem& problem, const AnyEncoding& encoding, const Termination& termination,
        std::uint64_t seed, std::vector<Observer*> observers = {}, RunOptions options = {});

    // --- what an optimizer uses ---
    std::size_t dimension() const { return genotype_bounds_.size(); }
    const Bounds& bounds() const { return genotype_bounds_; }
    Random& random() { return random_; }

    // Evaluates the columns of G into f (f.size() >= G.cols()). Past the budget, remaining
    // columns are not evaluated and get +inf. Returns how many columns were evaluated.
    std::size_t evaluate(const MatrixView& G, std::span<double> f);
    // One genotype. Returns +inf without evaluating when the budget is spent. Prefer batches:
    // this makes one virtual call per evaluation.
    double evaluate(std::span<const double> g);

    void end_initialization();  // records iteration 0
    void end_iteration();       // one more generation done
    // An optimizer that cannot go on (a converged CMA-ES with no restarts) says so.
    void stop_by_optimizer() { stop_reason_ = StopReason::optimizer; }
    bool should_stop();

    std::uint64_t iteration() const { return iteration_; }
    std::uint64_t evaluations() const { return evaluations_; }
    std::uint64_t remaining_evaluations() const;
    double best_fitness() const { return best_fitness_; }
    const Vector& best_genotype() const { return best_genotype_; }
    double elapsed_seconds() const;
    StopReason stop_reason() const { return stop_reason_; }
    const Termination& termination() const { return termination_; }

    // --- what the driver uses ---
    const AnyProblem& problem() const { return *problem_; }
    const AnyEncoding& encoding() const { return *encoding_; }
    void notify_begin(const RunInfo& info);

  private:
    void record_progress();
    void check_in_bounds(std::span<const double> g) const;

    const AnyProblem* problem_;
    const AnyEncoding* encoding_;
    Termination termination_;
    Random random_;
    std::vector<Observer*> observers_;
    RunOptions options_;
    Bounds genotype_bounds_;
    Matrix decision_scratch_;
    Vector single_decision_;
    std::uint64_t evaluations_ = 0;
    std::uint64_t iteration_ = 0;
    bool initialized_ = false;
    double best_fitness_;
    Vector best_genotype_;
    StopReason stop_reason_ = StopReason::none;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace starling
