#include "run_problem.hpp"

#include "starling/core/error.hpp"

#include <algorithm>

namespace starling::pagmo_bridge::detail {

RunLink::RunLink(Run& run) : run_(&run), genotype_(Eigen::Index(run.dimension())) {
    evaluations_at_boundary_ = run.evaluations();
}

void RunLink::end_iterations_every(std::uint64_t evaluations) {
    iteration_length_ = evaluations;
    since_boundary_ = 0;
}

void RunLink::end_initialization() {
    run_->end_initialization();
    evaluations_at_boundary_ = run_->evaluations();
}

void RunLink::end_iteration() {
    run_->end_iteration();
    evaluations_at_boundary_ = run_->evaluations();
}

void RunLink::close_partial_iteration() {
    if (run_->evaluations() > evaluations_at_boundary_) end_iteration();
}

void RunLink::load(const double* genotype, double* into) const {
    // pagmo's cmaes and xnes (without force_bounds) sample outside the box: such a point is
    // evaluated at its projection, so the Run never sees an out-of-box genotype.
    const Bounds& box = run_->bounds();
    for (Eigen::Index i = 0; i < box.lower.size(); ++i)
        into[i] = std::clamp(genotype[i], box.lower[i], box.upper[i]);
}

void RunLink::after_evaluations(std::uint64_t count) {
    if (iteration_length_ == 0) return;
    since_boundary_ += count;
    while (since_boundary_ >= iteration_length_) {
        since_boundary_ -= iteration_length_;
        end_iteration();
        if (run_->should_stop()) throw StopEvolution{};
    }
}

double RunLink::evaluate(const double* genotype) {
    if (run_->remaining_evaluations() == 0) throw StopEvolution{};
    load(genotype, genotype_.data());
    const double f = run_->evaluate(as_span(genotype_));
    after_evaluations(1);
    return as_pagmo_sees_it(f);
}

void RunLink::evaluate(const pagmo::vector_double& genotypes, pagmo::vector_double& fitness) {
    const auto n = std::size_t(genotype_.size());
    const auto count = Eigen::Index(genotypes.size() / n);
    if (run_->remaining_evaluations() == 0) throw StopEvolution{};
    if (batch_.cols() < count) batch_.resize(Eigen::Index(n), count);
    for (Eigen::Index j = 0; j < count; ++j)
        load(genotypes.data() + std::size_t(j) * n, batch_.col(j).data());
    fitness.resize(std::size_t(count));
    const std::size_t evaluated = run_->evaluate(batch_.leftCols(count), fitness);
    // The budget ran out inside the batch: the Run evaluated what it allowed, and pagmo must not
    // see the +inf placeholders of the rest as real evaluations.
    if (evaluated < std::size_t(count)) throw StopEvolution{};
    for (double& f : fitness)
        f = as_pagmo_sees_it(f);
    after_evaluations(evaluated);
}

pagmo::vector_double RunProblem::fitness(const pagmo::vector_double& genotype) const {
    if (!link_) throw Error("pagmo bridge: a default-constructed RunProblem was evaluated");
    return {link_->evaluate(genotype.data())};
}

pagmo::vector_double RunProblem::batch_fitness(const pagmo::vector_double& genotypes) const {
    if (!link_) throw Error("pagmo bridge: a default-constructed RunProblem was evaluated");
    pagmo::vector_double f;
    link_->evaluate(genotypes, f);
    return f;
}

std::pair<pagmo::vector_double, pagmo::vector_double> RunProblem::get_bounds() const {
    if (!link_) return {{0.0}, {1.0}};
    const Bounds& box = link_->run().bounds();
    return {pagmo::vector_double(box.lower.data(), box.lower.data() + box.lower.size()),
            pagmo::vector_double(box.upper.data(), box.upper.data() + box.upper.size())};
}

}  // namespace starling::pagmo_bridge::detail
