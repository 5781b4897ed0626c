#pragma once
// The UDP a pagmo algorithm sees when it runs as a starling optimizer: every evaluation goes
// through the starling Run, so the Run's exact evaluation budget, best-so-far tracking and
// convergence trace apply to pagmo's algorithms unchanged.
//
// pagmo's evolve() cannot be paused from outside, so the bridge ends it from inside: when the
// budget is spent, or when a stop condition holds at an iteration boundary, the UDP throws
// StopEvolution, which unwinds through pagmo (it keeps no state that the unwinding could corrupt:
// the population is a by-value argument) and is caught by PagmoOptimizer::optimize.

#include "starling/pagmo/isa_guard.hpp"

#include "starling/core/run.hpp"

#include <pagmo/threading.hpp>
#include <pagmo/types.hpp>

#include <cstdint>
#include <limits>
#include <string>
#include <utility>

namespace starling::pagmo_bridge::detail {

// Ends a pagmo evolve() call because the run must stop. Never escapes PagmoOptimizer::optimize.
struct StopEvolution {};

// The one Run a pagmo run evaluates through, shared by every copy of the UDP (pagmo copies the
// problem into each population it makes).
class RunLink {
  public:
    explicit RunLink(Run& run);

    Run& run() { return *run_; }
    // The optimizer's own iteration marks, through the link so that it knows where the last
    // iteration ended.
    void end_initialization();
    void end_iteration();
    // For algorithms that run a whole schedule in one evolve() call: end a starling iteration
    // every `evaluations` evaluations from now on (0: the optimizer ends iterations itself).
    void end_iterations_every(std::uint64_t evaluations);
    // Ends the current iteration if evaluations were made since the last one ended (the partial
    // generation a spent budget interrupts still shows in the trace).
    void close_partial_iteration();
    // Show pagmo this finite value instead of +inf (the Run still records +inf). For algorithms
    // whose arithmetic on fitness values breaks on +inf (see AlgorithmRecipe::finite_infeasible).
    void replace_infinity_by(double penalty) { infinity_replacement_ = penalty; }

    double evaluate(const double* genotype);
    // pagmo's batch layout: genotypes one after the other.
    void evaluate(const pagmo::vector_double& genotypes, pagmo::vector_double& fitness);

  private:
    void load(const double* genotype, double* into) const;
    void after_evaluations(std::uint64_t count);
    double as_pagmo_sees_it(double f) const {
        return f == std::numeric_limits<double>::infinity() ? infinity_replacement_ : f;
    }

    Run* run_;
    Vector genotype_;
    Matrix batch_;
    std::uint64_t iteration_length_ = 0;
    std::uint64_t since_boundary_ = 0;
    std::uint64_t evaluations_at_boundary_ = 0;
    double infinity_replacement_ = std::numeric_limits<double>::infinity();
};

class RunProblem {
  public:
    RunProblem() = default;  // pagmo requires it; never evaluated
    explicit RunProblem(RunLink& link) : link_(&link) {}

    pagmo::vector_double fitness(const pagmo::vector_double& genotype) const;
    pagmo::vector_double batch_fitness(const pagmo::vector_double& genotypes) const;
    bool has_batch_fitness() const { return true; }
    std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const;
    std::string get_name() const { return "starling run"; }
    // Every copy evaluates through the same Run: never concurrently.
    pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::none; }

  private:
    RunLink* link_ = nullptr;
};

}  // namespace starling::pagmo_bridge::detail
