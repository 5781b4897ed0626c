#pragma once
// The Problem concept and its type-erased handle AnyProblem.
//
// A problem is any class with name(), dimension(), bounds() and a const evaluate(x) -> double
// that is minimised. Optional parts are detected at compile time:
//   evaluate_batch(X, out)   a whole population at once (one column per individual);
//   terms(x) -> Evaluation   named cost terms and feasibility, for reports;
//   anchor() -> optional<ChainAnchor>   start/goal of a chain of points (paths);
//   known_optimum() -> optional<KnownOptimum>;
//   describe_solution(x) -> json   a solution as users want to read it (waypoints...);
//   metadata() -> json   what a report needs to draw the problem (scenario file, DEM...).
//   evaluate_constrained(x) -> ConstrainedCost   the cost and the constraint violation (>= 0,
//       0 = feasible; constraints.hpp), and optionally evaluate_constrained_batch(X, out).
//       evaluate(x) stays the death-penalised value (+inf when infeasible), so a caller that
//       knows nothing of constraints never takes an infeasible solution for a good one;
//       optionally evaluate_constrained(x, CostOfInfeasible): when told `skippable` (the rule
//       reads no cost of a solution with violation > 0), the problem may leave out the terms
//       that only add to the cost of such a solution and answer +inf as its cost;
//   sample_initial(x, rng)   one decision vector from the problem's own initial distribution
//       (run_settings.hpp: initialization: problem).
//
// Threading: evaluate() is const but a problem may keep mutable scratch space, so one problem
// object is used by one thread at a time. AnyProblem copies are deep (clone), and large
// immutable data (terrain) is shared between copies through shared_ptr<const T>.

#include "starling/core/constraints.hpp"
#include "starling/core/random.hpp"
#include "starling/core/types.hpp"

#include <nlohmann/json.hpp>

#include <concepts>
#include <limits>
#include <memory>
#include <span>
#include <string>

namespace starling {

template <class P>
concept Problem = requires(const P& p, std::span<const double> x) {
    { p.name() } -> std::convertible_to<std::string>;
    { p.dimension() } -> std::convertible_to<std::size_t>;
    { p.bounds() } -> std::convertible_to<const Bounds&>;
    { p.evaluate(x) } -> std::convertible_to<double>;
};

template <class P>
concept HasBatchEvaluate = requires(const P& p, const MatrixView& X, std::span<double> out) {
    p.evaluate_batch(X, out);
};
template <class P>
concept HasTerms = requires(const P& p, std::span<const double> x) {
    { p.terms(x) } -> std::convertible_to<Evaluation>;
};
template <class P>
concept HasAnchor = requires(const P& p) {
    { p.anchor() } -> std::convertible_to<std::optional<ChainAnchor>>;
};
template <class P>
concept HasKnownOptimum = requires(const P& p) {
    { p.known_optimum() } -> std::convertible_to<std::optional<KnownOptimum>>;
};
template <class P>
concept HasDescribeSolution = requires(const P& p, std::span<const double> x) {
    { p.describe_solution(x) } -> std::convertible_to<nlohmann::json>;
};
template <class P>
concept HasMetadata = requires(const P& p) {
    { p.metadata() } -> std::convertible_to<nlohmann::json>;
};

template <class P>
concept HasConstrainedEvaluate = requires(const P& p, std::span<const double> x) {
    { p.evaluate_constrained(x) } -> std::convertible_to<ConstrainedCost>;
};
// The second form comes in addition to the first (a problem that has it has both).
template <class P>
concept HasSkippableCostEvaluate = HasConstrainedEvaluate<P> &&
    requires(const P& p, std::span<const double> x, CostOfInfeasible need) {
    { p.evaluate_constrained(x, need) } -> std::convertible_to<ConstrainedCost>;
};
template <class P>
concept HasConstrainedBatch = requires(const P& p, const MatrixView& X,
                                       std::span<ConstrainedCost> out) {
    p.evaluate_constrained_batch(X, out);
};
template <class P>
concept HasInitialSampler = requires(const P& p, std::span<double> x, Random& rng) {
    p.sample_initial(x, rng);
};

// NaN is never a fitness: it is read as +inf (infeasible), so comparisons stay well-defined.
inline double sanitize_fitness(double f) {
    return f != f ? std::numeric_limits<double>::infinity() : f;
}

[[noreturn]] void throw_no_initial_sampler(const std::string& problem);

class AnyProblem {
  public:
    AnyProblem() = default;
    template <Problem P>
    requires(!std::same_as<std::remove_cvref_t<P>, AnyProblem>)
        AnyProblem(P problem)  // NOLINT: implicit by design, like pagmo::problem
        : self_(std::make_unique<Model<P>>(std::move(problem))) {}

    AnyProblem(const AnyProblem& other) : self_(other.self_ ? other.self_->clone() : nullptr) {}
    AnyProblem(AnyProblem&&) noexcept = default;
    AnyProblem& operator=(const AnyProblem& other) {
        if (this != &other) self_ = other.self_ ? other.self_->clone() : nullptr;
        return *this;
    }
    AnyProblem& operator=(AnyProblem&&) noexcept = default;

    bool empty() const { return !self_; }
    std::string name() const { return self_->name(); }
    std::size_t dimension() const { return self_->dimension(); }
    const Bounds& bounds() const { return self_->bounds(); }
    double evaluate(std::span<const double> x) const {
        return sanitize_fitness(self_->evaluate(x));
    }
    // Evaluates every column of X into out (out.size() == X.cols()). One virtual call per batch.
    void evaluate_batch(const MatrixView& X, std::span<double> out) const {
        self_->evaluate_batch(X, out);
    }
    // Costs and violations of every column of X. A problem without a violation measure reports
    // its cost with violation 0 (measures_violation() is false). With `skippable`, the cost of
    // a column whose violation is > 0 may be +inf (constraints.hpp, CostOfInfeasible).
    void evaluate_constrained_batch(const MatrixView& X, std::span<ConstrainedCost> out,
                                    CostOfInfeasible need = CostOfInfeasible::needed) const {
        self_->evaluate_constrained_batch(X, out, need);
    }
    bool measures_violation() const { return self_->measures_violation(); }
    bool has_initial_sampler() const { return self_->has_initial_sampler(); }
    // Throws starling::Error when the problem has no initial distribution of its own.
    void sample_initial(std::span<double> x, Random& rng) const { self_->sample_initial(x, rng); }
    Evaluation terms(std::span<const double> x) const { return self_->terms(x); }
    std::optional<ChainAnchor> anchor() const { return self_->anchor(); }
    std::optional<KnownOptimum> known_optimum() const { return self_->known_optimum(); }
    nlohmann::json describe_solution(std::span<const double> x) const {
        return self_->describe_solution(x);
    }
    nlohmann::json metadata() const { return self_->metadata(); }

    // The concrete problem, when it is a T (nullptr otherwise), like pagmo's extract<T>().
    template <class T>
    const T* extract() const {
        auto* model = dynamic_cast<const Model<T>*>(self_.get());
        return model ? &model->value : nullptr;
    }

  private:
    struct Concept {
        virtual ~Concept() = default;
        virtual std::unique_ptr<Concept> clone() const = 0;
        virtual std::string name() const = 0;
        virtual std::size_t dimension() const = 0;
        virtual const Bounds& bounds() const = 0;
        virtual double evaluate(std::span<const double> x) const = 0;
        virtual void evaluate_batch(const MatrixView& X, std::span<double> out) const = 0;
        virtual void evaluate_constrained_batch(const MatrixView& X, std::span<ConstrainedCost> out,
                                                CostOfInfeasible need) const = 0;
        virtual bool measures_violation() const = 0;
        virtual bool has_initial_sampler() const = 0;
        virtual void sample_initial(std::span<double> x, Random& rng) const = 0;
        virtual Evaluation terms(std::span<const double> x) const = 0;
        virtual std::optional<ChainAnchor> anchor() const = 0;
        virtual std::optional<KnownOptimum> known_optimum() const = 0;
        virtual nlohmann::json describe_solution(std::span<const double> x) const = 0;
        virtual nlohmann::json metadata() const = 0;
    };

    template <class P>
    struct Model final : Concept {
        explicit Model(P p) : value(std::move(p)) {}
        std::unique_ptr<Concept> clone() const override { return std::make_unique<Model>(value); }
        std::string name() const override { return value.name(); }
        std::size_t dimension() const override { return value.dimension(); }
        const Bounds& bounds() const override { return value.bounds(); }
        double evaluate(std::span<const double> x) const override { return value.evaluate(x); }
        void evaluate_batch(const MatrixView& X, std::span<double> out) const override {
            if constexpr (HasBatchEvaluate<P>) {
                value.evaluate_batch(X, out);
                for (double& f : out)
                    f = sanitize_fitness(f);
            } else {
                // The loop is here, inside the concrete type, so evaluate() inlines.
                for (Eigen::Index j = 0; j < X.cols(); ++j)
                    out[std::size_t(j)] = sanitize_fitness(value.evaluate(column(X, j)));
            }
        }
        void evaluate_constrained_batch(const MatrixView& X, std::span<ConstrainedCost> out,
                                        [[maybe_unused]] CostOfInfeasible need) const override {
            if constexpr (HasConstrainedBatch<P>) {
                value.evaluate_constrained_batch(X, out);
            } else {
                for (Eigen::Index j = 0; j < X.cols(); ++j) {
                    if constexpr (HasSkippableCostEvaluate<P>)
                        out[std::size_t(j)] = value.evaluate_constrained(column(X, j), need);
                    else if constexpr (HasConstrainedEvaluate<P>)
                        out[std::size_t(j)] = value.evaluate_constrained(column(X, j));
                    else
                        out[std::size_t(j)] = {sanitize_fitness(value.evaluate(column(X, j))), 0.0};
                }
            }
        }
        bool measures_violation() const override {
            return HasConstrainedEvaluate<P> || HasConstrainedBatch<P>;
        }
        bool has_initial_sampler() const override { return HasInitialSampler<P>; }
        void sample_initial(std::span<double> x, Random& rng) const override {
            if constexpr (HasInitialSampler<P>)
                value.sample_initial(x, rng);
            else
                throw_no_initial_sampler(value.name());
        }
        Evaluation terms(std::span<const double> x) const override {
            if constexpr (HasTerms<P>) {
                Evaluation e = value.terms(x);
                e.fitness = sanitize_fitness(e.fitness);
                return e;
            } else if constexpr (HasConstrainedEvaluate<P>) {
                const ConstrainedCost c = value.evaluate_constrained(x);
                const bool feasible =
                    c.violation == 0.0 &&
                    sanitize_fitness(c.cost) < std::numeric_limits<double>::infinity();
                return Evaluation{
                    feasible ? sanitize_fitness(c.cost) : std::numeric_limits<double>::infinity(),
                    feasible,
                    {},
                    c.violation};
            } else {
                double f = sanitize_fitness(value.evaluate(x));
                return Evaluation{f, f < std::numeric_limits<double>::infinity(), {}};
            }
        }
        std::optional<ChainAnchor> anchor() const override {
            if constexpr (HasAnchor<P>)
                return value.anchor();
            else
                return std::nullopt;
        }
        std::optional<KnownOptimum> known_optimum() const override {
            if constexpr (HasKnownOptimum<P>)
                return value.known_optimum();
            else
                return std::nullopt;
        }
        nlohmann::json describe_solution(std::span<const double> x) const override {
            if constexpr (HasDescribeSolution<P>)
                return value.describe_solution(x);
            else
                return nlohmann::json{{"x", std::vector<double>(x.begin(), x.end())}};
        }
        nlohmann::json metadata() const override {
            if constexpr (HasMetadata<P>)
                return value.metadata();
            else
                return nlohmann::json::object();
        }
        P value;
    };

    std::unique_ptr<Concept> self_;
};

}  // namespace starling
