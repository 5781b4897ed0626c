#include "starling/run.hpp"

#include "starling/error.hpp"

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
      best_fitness_(std::numeric_limits<double>::infinity()),
      start_(std::chrono::steady_clock::now()) {
    if (!termination_.any())
        throw Error("a run needs a termination: evaluations, iterations, target or seconds");
    if (encoding.decision_dimension() != problem.dimension())
        throw Error(fmt::format("encoding '{}' decodes to {} values but problem '{}' has {}",
                                encoding.name(), encoding.decision_dimension(), problem.name(),
                                problem.dimension()));
    single_decision_.resize(Eigen::Index(problem.dimension()));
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

std::size_t Run::evaluate(const MatrixView& G, std::span<double> f) {
    const auto columns = std::size_t(G.cols());
    if (f.size() < columns) throw Error("Run::evaluate: fitness buffer smaller than the batch");
    if (std::size_t(G.rows()) != dimension())
        throw Error("Run::evaluate: genotype matrix has the wrong number of rows");
    const std::size_t count =
        std::size_t(std::min<std::uint64_t>(columns, remaining_evaluations()));
    for (std::size_t j = count; j < columns; ++j)
        f[j] = std::numeric_limits<double>::infinity();
    if (count == 0) return 0;
    if (options_.check_bounds)
        for (std::size_t j = 0; j < count; ++j)
            check_in_bounds(column(G, Eigen::Index(j)));

    // Scratch for decoded vectors grows to the largest batch seen, then is reused: no
    // allocation per evaluation or per generation.
    if (decision_scratch_.cols() < Eigen::Index(count))
        decision_scratch_.resize(Eigen::Index(problem_->dimension()), Eigen::Index(count));
    auto decoded = decision_scratch_.leftCols(Eigen::Index(count));
    encoding_->decode_batch(G.leftCols(Eigen::Index(count)), decoded);
    problem_->evaluate_batch(decoded, f.first(count));

    for (std::size_t j = 0; j < count; ++j) {
        if (f[j] < best_fitness_) {
            best_fitness_ = f[j];
            best_genotype_ = G.col(Eigen::Index(j));
        }
    }
    evaluations_ += count;
    return count;
}

double Run::evaluate(std::span<const double> g) {
    if (remaining_evaluations() == 0) return std::numeric_limits<double>::infinity();
    if (g.size() != dimension()) throw Error("Run::evaluate: genotype has the wrong size");
    if (options_.check_bounds) check_in_bounds(g);
    encoding_->decode(g, as_span(single_decision_));
    const double f = problem_->evaluate(as_span(single_decision_));
    if (f < best_fitness_) {
        best_fitness_ = f;
        best_genotype_ = Eigen::Map<const Vector>(g.data(), Eigen::Index(g.size()));
    }
    ++evaluations_;
    return f;
}

double Run::elapsed_seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Run::notify_begin(const RunInfo& info) {
    for (Observer* o : observers_)
        o->on_begin(info);
}

void Run::record_progress() {
    const Progress p{iteration_, evaluations_, best_fitness_, elapsed_seconds()};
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
    else if (termination_.target && best_fitness_ <= *termination_.target)
        stop_reason_ = StopReason::target;
    else if (termination_.seconds && elapsed_seconds() >= *termination_.seconds)
        stop_reason_ = StopReason::seconds;
    return stop_reason_ != StopReason::none;
}

}  // namespace starling
