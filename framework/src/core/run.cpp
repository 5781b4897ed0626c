#include "starling/core/run.hpp"

#include "starling/core/error.hpp"

#include <fmt/format.h>

#include <limits>

namespace starling {

Run::Run(const AnyProblem& problem, const AnyEncoding& encoding, const Termination& termination,
         std::uint64_t seed, std::vector<Observer*> observers, RunOptions options)
    : problem_(&problem),
      encoding_(&encoding),
      termination_(termination),
      random_(seed),
      observers_(std::move(observers)),
      options_(options),
      genotype_bounds_(encoding.genotype_bounds()),
      best_(worst()),
      start_(std::chrono::steady_clock::now()) {
    if (!termination_.any())
        throw Error("a run needs a termination: evaluations, iterations, target or seconds");
    if (encoding.decision_dimension() != problem.dimension())
        throw Error(fmt::format("encoding '{}' decodes to {} values but problem '{}' has {}",
                                encoding.name(), encoding.decision_dimension(), problem.name(),
                                problem.dimension()));
    single_decision_.resize(Eigen::Index(problem.dimension()));
    uses_violation_ = uses_violation();
    best_genotype_ = (genotype_bounds_.lower + genotype_bounds_.upper) / 2.0;
}

std::uint64_t Run::remaining_evaluations() const {
    if (!termination_.evaluations) return std::numeric_limits<std::uint64_t>::max();
    return *termination_.evaluations > evaluations_ ? *termination_.evaluations - evaluations_ : 0;
}

void Run::check_in_bounds(std::span<const double> g) const {
    if (!genotype_bounds_.contains(g)) {
        for (std::size_t i = 0; i < g.size(); ++i) {
            const auto ii = Eigen::Index(i);
            if (!(g[i] >= genotype_bounds_.lower[ii] && g[i] <= genotype_bounds_.upper[ii]))
                throw Error(fmt::format(
                    "optimizer asked for genotype[{}] = {} outside [{}, {}] (evaluation {})", i,
                    g[i], genotype_bounds_.lower[ii], genotype_bounds_.upper[ii], evaluations_));
        }
        throw Error("optimizer asked for a genotype of the wrong size");
    }
}

Fitness Run::worst() {
    Fitness f;
    f.tier = std::numeric_limits<int>::max();
    return f;
}

bool Run::uses_violation() const {
    return options_.settings.constraints.rule != ConstraintRule::death &&
           problem_->measures_violation();
}

bool Run::initializes_from_problem() const {
    return options_.settings.initialization == Initialization::problem &&
           problem_->has_initial_sampler() && encoding_->can_encode();
}

void Run::initialize(MatrixOut G) {
    if (std::size_t(G.rows()) != dimension())
        throw Error("Run::initialize: genotype matrix has the wrong number of rows");
    const bool from_problem = initializes_from_problem();
    // Columns outer, coordinates inner: the order the random numbers are drawn in is part of a
    // run's reproducibility.
    for (Eigen::Index i = 0; i < G.cols(); ++i) {
        auto g = column(G, i);
        if (from_problem) {
            problem_->sample_initial(as_span(single_decision_), random_);
            encoding_->encode(as_span(single_decision_), g);
            genotype_bounds_.clamp(g);
        } else {
            for (Eigen::Index d = 0; d < G.rows(); ++d)
                g[std::size_t(d)] =
                    random_.uniform(genotype_bounds_.lower[d], genotype_bounds_.upper[d]);
        }
    }
}

void Run::evaluate_columns(const MatrixView& G, std::span<Fitness> f) {
    const auto count = std::size_t(G.cols());
    // Scratch grows to the largest batch seen, then is reused: no allocation per evaluation or
    // per generation.
    if (decision_scratch_.cols() < Eigen::Index(count))
        decision_scratch_.resize(Eigen::Index(problem_->dimension()), Eigen::Index(count));
    auto decoded = decision_scratch_.leftCols(Eigen::Index(count));
    encoding_->decode_batch(G, decoded);
    const ConstraintHandling& handling = options_.settings.constraints;
    if (uses_violation_) {
        if (constrained_scratch_.size() < count) constrained_scratch_.resize(count);
        const auto answers = std::span<ConstrainedCost>(constrained_scratch_).first(count);
        problem_->evaluate_constrained_batch(decoded, answers, cost_of_infeasible(handling.rule));
        for (std::size_t j = 0; j < count; ++j)
            f[j] = judge(answers[j], handling);
    } else {
        // The death penalty needs no violation: the problem's own evaluate() is the fast one
        // (it may stop at the first infinite term).
        if (cost_scratch_.size() < count) cost_scratch_.resize(count);
        const auto costs = std::span<double>(cost_scratch_).first(count);
        problem_->evaluate_batch(decoded, costs);
        for (std::size_t j = 0; j < count; ++j) {
            f[j] = judge({costs[j], 0.0}, handling);
            if (handling.rule != ConstraintRule::death &&
                !(costs[j] < std::numeric_limits<double>::infinity()))
                fell_back_to_cost_ = true;
        }
    }
}

std::size_t Run::evaluate(const MatrixView& G, std::span<Fitness> f) {
    const auto columns = std::size_t(G.cols());
    if (f.size() < columns) throw Error("Run::evaluate: fitness buffer smaller than the batch");
    if (std::size_t(G.rows()) != dimension())
        throw Error("Run::evaluate: genotype matrix has the wrong number of rows");
    const std::size_t count =
        std::size_t(std::min<std::uint64_t>(columns, remaining_evaluations()));
    for (std::size_t j = count; j < columns; ++j)
        f[j] = worst();
    if (count == 0) return 0;
    if (options_.check_bounds)
        for (std::size_t j = 0; j < count; ++j)
            check_in_bounds(column(G, Eigen::Index(j)));

    evaluate_columns(G.leftCols(Eigen::Index(count)), f.first(count));
    for (std::size_t j = 0; j < count; ++j) {
        if (f[j] < best_) {
            best_ = f[j];
            best_genotype_ = G.col(Eigen::Index(j));
        }
    }
    evaluations_ += count;
    return count;
}

Fitness Run::evaluate_one(std::span<const double> g) {
    if (g.size() != dimension()) throw Error("Run::evaluate: genotype has the wrong size");
    Fitness f;
    evaluate(Eigen::Map<const Matrix>(g.data(), Eigen::Index(g.size()), 1), std::span(&f, 1));
    return f;
}

std::size_t Run::evaluate(const MatrixView& G, std::span<double> f) {
    const auto columns = std::size_t(G.cols());
    if (f.size() < columns) throw Error("Run::evaluate: fitness buffer smaller than the batch");
    if (fitness_scratch_.size() < columns) fitness_scratch_.resize(columns);
    const auto verdicts = std::span<Fitness>(fitness_scratch_).first(columns);
    const std::size_t count = evaluate(G, verdicts);
    for (std::size_t j = 0; j < columns; ++j)
        f[j] = j < count ? scalar_fitness(verdicts[j], options_.settings.constraints)
                         : std::numeric_limits<double>::infinity();
    return count;
}

double Run::evaluate(std::span<const double> g) {
    if (remaining_evaluations() == 0) return std::numeric_limits<double>::infinity();
    return scalar_fitness(evaluate_one(g), options_.settings.constraints);
}

double Run::elapsed_seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Run::notify_begin(const RunInfo& info) {
    for (Observer* o : observers_)
        o->on_begin(info);
}

void Run::record_progress() {
    const Progress p{iteration_, evaluations_, best_fitness(), elapsed_seconds(), best_.violation};
    for (Observer* o : observers_)
        if (o->on_iteration(p) == Verdict::stop && stop_reason_ == StopReason::none)
            stop_reason_ = StopReason::observer;
}

void Run::end_initialization() {
    initialized_ = true;
    iteration_ = 0;
    record_progress();
}

void Run::end_iteration() {
    if (!initialized_) end_initialization();
    ++iteration_;
    record_progress();
}

bool Run::should_stop() {
    if (stop_reason_ != StopReason::none) return true;
    if (termination_.evaluations && evaluations_ >= *termination_.evaluations)
        stop_reason_ = StopReason::evaluations;
    else if (termination_.iterations && initialized_ && iteration_ >= *termination_.iterations)
        stop_reason_ = StopReason::iterations;
    else if (termination_.target && best_fitness() <= *termination_.target)
        stop_reason_ = StopReason::target;
    else if (termination_.seconds && elapsed_seconds() >= *termination_.seconds)
        stop_reason_ = StopReason::seconds;
    return stop_reason_ != StopReason::none;
}

}  // namespace starling
