#pragma once
// StarlingUdp: any starling problem, seen through any encoding, as a pagmo user-defined problem
// (UDP), so that pagmo's own algorithms, islands and archipelagos can optimise it.
//
//   starling::AnyProblem problem = ...;                       // e.g. from the registry
//   starling::AnyEncoding encoding = starling::make_encoding(registry, "cartesian", problem);
//   pagmo::problem prob{starling::pagmo_bridge::StarlingUdp(problem, encoding)};
//   pagmo::population pop{prob, 20u, 42u};
//   pop = pagmo::algorithm{pagmo::de(100u)}.evolve(pop);
//
// pagmo sees the encoding's genotype box and minimises the problem's fitness of the decoded
// genotype. Genotypes outside the box (cmaes and xnes without force_bounds propose them) are
// evaluated at their projection onto the box, so the problem never sees an out-of-box vector.
// Every evaluation is counted in a counter shared by all copies of the UDP (pagmo copies UDPs
// freely: into each problem, population and island), readable through evaluations().
// Infeasible solutions keep their +inf fitness: pagmo orders +inf correctly (see docs/pagmo.md).
//
// Thread safety: "basic", as pagmo defines it: distinct copies may evaluate concurrently (each
// copy owns its problem, encoding and scratch space), one copy is used by one thread at a time.

#include "starling/pagmo/isa_guard.hpp"

#include "starling/core/encoding.hpp"
#include "starling/core/problem.hpp"

#include <pagmo/threading.hpp>
#include <pagmo/types.hpp>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>

namespace starling::pagmo_bridge {

class StarlingUdp {
  public:
    // pagmo requires a default constructor; a default-constructed UDP has no problem and must not
    // be evaluated (fitness() throws starling::Error).
    StarlingUdp() = default;
    StarlingUdp(AnyProblem problem, AnyEncoding encoding);

    // --- the pagmo UDP interface ---
    pagmo::vector_double fitness(const pagmo::vector_double& genotype) const;
    // pagmo's batch layout: the genotypes one after the other, genotype_dimension() values each.
    pagmo::vector_double batch_fitness(const pagmo::vector_double& genotypes) const;
    bool has_batch_fitness() const { return true; }
    std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const;
    std::string get_name() const;
    std::string get_extra_info() const;
    pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::basic; }

    // --- for starling users ---
    // Evaluations made by this UDP and every copy of it.
    std::uint64_t evaluations() const;
    const AnyProblem& problem() const { return problem_; }
    const AnyEncoding& encoding() const { return encoding_; }
    // The decision vector a genotype stands for (after projection onto the genotype box).
    Vector decode(const pagmo::vector_double& genotype) const;

  private:
    void check_ready(std::size_t values) const;
    // Copies a genotype into scratch, projected onto the genotype box.
    void load_genotype(const double* genotype, std::span<double> into) const;

    AnyProblem problem_;
    AnyEncoding encoding_;
    std::shared_ptr<std::atomic<std::uint64_t>> evaluations_;
    // Scratch reused between calls (a copy gets its own: see the thread-safety note).
    mutable Vector genotype_scratch_;
    mutable Vector decision_scratch_;
    mutable Matrix genotype_batch_;
    mutable Matrix decision_batch_;
};

}  // namespace starling::pagmo_bridge
