#pragma once
// A Run is what an optimizer works against: the problem seen through an encoding (so the
// optimizer sees only a genotype box and a fitness), a random source, the termination rule and
// the observers. It counts evaluations exactly, keeps the best genotype ever evaluated, and
// never lets an evaluation past the budget happen.
//
// It also applies the run's settings (run_settings.hpp): the constraint rule, through which
// every evaluation becomes a Fitness that optimizers compare with < (constraints.hpp), and the
// initial distribution.
//
// An optimizer's loop is:
//   the initial population                   run.initialize(G); run.evaluate(G, f)
//   run.end_initialization();
//   while (!run.should_stop()) { ...; run.evaluate(G, f); ...; run.end_iteration(); }
// with f a std::vector<Fitness>. The std::span<double> forms are the 0.1.0 interface, kept for
// optimizers that need a scalar: see scalar_fitness() for what they see under each rule.

#include "starling/core/encoding.hpp"
#include "starling/core/observer.hpp"
#include "starling/core/problem.hpp"
#include "starling/core/random.hpp"
#include "starling/core/run_settings.hpp"
#include "starling/core/termination.hpp"

#include <chrono>
#include <span>
#include <vector>

namespace starling {

struct RunOptions {
    // Throw if an optimizer asks for a genotype outside the genotype box (tests turn this on).
    bool check_bounds = false;
    RunSettings settings;  // constraint rule and initial distribution
};

class Run {
  public:
    Run(const AnyProblem& problem, const AnyEncoding& encoding, const Termination& termination,
        std::uint64_t seed, std::vector<Observer*> observers = {}, RunOptions options = {});

    // --- what an optimizer uses ---
    std::size_t dimension() const { return genotype_bounds_.size(); }
    const Bounds& bounds() const { return genotype_bounds_; }
    Random& random() { return random_; }

    // Fills every column of G from the run's initial distribution: uniform in the genotype box,
    // or the problem's own sampler seen through the encoding (run_settings.hpp).
    void initialize(MatrixOut G);
    // Does initialize() draw from the problem's own distribution (not uniformly)?
    bool initializes_from_problem() const;

    // Evaluates the columns of G into f (f.size() >= G.cols()). Past the budget, remaining
    // columns are not evaluated and get the worst fitness. Returns how many were evaluated.
    std::size_t evaluate(const MatrixView& G, std::span<Fitness> f);
    // One genotype; the worst fitness without evaluating when the budget is spent. Prefer
    // batches: this makes for one genotype the two virtual calls (decode_batch on the encoding,
    // evaluate_batch or evaluate_constrained_batch on the problem) that evaluate() makes for a
    // whole population.
    Fitness evaluate_one(std::span<const double> g);
    // The scalar forms (see scalar_fitness()).
    std::size_t evaluate(const MatrixView& G, std::span<double> f);
    double evaluate(std::span<const double> g);

    void end_initialization();  // records iteration 0
    void end_iteration();       // one more generation done
    // An optimizer that cannot go on (a converged CMA-ES with no restarts) says so.
    void stop_by_optimizer() { stop_reason_ = StopReason::optimizer; }
    bool should_stop();

    std::uint64_t iteration() const { return iteration_; }
    std::uint64_t evaluations() const { return evaluations_; }
    std::uint64_t remaining_evaluations() const;
    // The best solution so far under the run's constraint rule.
    const Fitness& best() const { return best_; }
    // Its cost when it is feasible, +inf otherwise (what traces and results show).
    double best_fitness() const { return best_.reported(); }
    const Vector& best_genotype() const { return best_genotype_; }
    const ConstraintHandling& constraints() const { return options_.settings.constraints; }
    // A verdict worse than any evaluation's (what unevaluated columns get).
    static Fitness worst();
    // True when, under the deb rule, the problem returned +inf without a violation measure, so
    // infeasible solutions were compared by cost alone.
    bool fell_back_to_cost() const { return fell_back_to_cost_; }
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
    // Decodes and evaluates the first `count` columns of G into f.
    void evaluate_columns(const MatrixView& G, std::span<Fitness> f);
    bool uses_violation() const;

    const AnyProblem* problem_;
    const AnyEncoding* encoding_;
    Termination termination_;
    Random random_;
    std::vector<Observer*> observers_;
    RunOptions options_;
    Bounds genotype_bounds_;
    Matrix decision_scratch_;
    Vector single_decision_;
    std::vector<double> cost_scratch_;
    std::vector<ConstrainedCost> constrained_scratch_;
    std::vector<Fitness> fitness_scratch_;
    std::uint64_t evaluations_ = 0;
    std::uint64_t iteration_ = 0;
    bool initialized_ = false;
    Fitness best_;
    Vector best_genotype_;
    bool fell_back_to_cost_ = false;
    bool uses_violation_ = false;
    StopReason stop_reason_ = StopReason::none;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace starling
