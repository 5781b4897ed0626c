#include "starling/pagmo/problem_adapter.hpp"

#include "starling/core/error.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace starling::pagmo_bridge {

StarlingUdp::StarlingUdp(AnyProblem problem, AnyEncoding encoding)
    : problem_(std::move(problem)),
      encoding_(std::move(encoding)),
      evaluations_(std::make_shared<std::atomic<std::uint64_t>>(0)) {
    if (problem_.empty() || encoding_.empty())
        throw Error("StarlingUdp needs a problem and an encoding");
    if (encoding_.decision_dimension() != problem_.dimension())
        throw Error(fmt::format("encoding '{}' decodes to {} values but problem '{}' has {}",
                                encoding_.name(), encoding_.decision_dimension(), problem_.name(),
                                problem_.dimension()));
    genotype_scratch_.resize(Eigen::Index(encoding_.genotype_dimension()));
    decision_scratch_.resize(Eigen::Index(problem_.dimension()));
}

void StarlingUdp::check_ready(std::size_t values) const {
    if (problem_.empty())
        throw Error("StarlingUdp: evaluated without a problem (default-constructed)");
    const std::size_t n = encoding_.genotype_dimension();
    if (values % n != 0 || values == 0)
        throw Error(
            fmt::format("StarlingUdp '{}': got {} values, not a multiple of the genotype "
                        "dimension {}",
                        get_name(), values, n));
}

void StarlingUdp::load_genotype(const double* genotype, std::span<double> into) const {
    const Bounds& box = encoding_.genotype_bounds();
    for (std::size_t i = 0; i < into.size(); ++i) {
        const auto ii = Eigen::Index(i);
        into[i] = std::clamp(genotype[i], box.lower[ii], box.upper[ii]);
    }
}

pagmo::vector_double StarlingUdp::fitness(const pagmo::vector_double& genotype) const {
    check_ready(genotype.size());
    if (genotype.size() != encoding_.genotype_dimension())
        throw Error(fmt::format("StarlingUdp '{}': fitness() got {} values, expected {}",
                                get_name(), genotype.size(), encoding_.genotype_dimension()));
    load_genotype(genotype.data(), as_span(genotype_scratch_));
    encoding_.decode(as_span(genotype_scratch_), as_span(decision_scratch_));
    const double f = problem_.evaluate(as_span(decision_scratch_));
    evaluations_->fetch_add(1, std::memory_order_relaxed);
    return {f};
}

pagmo::vector_double StarlingUdp::batch_fitness(const pagmo::vector_double& genotypes) const {
    check_ready(genotypes.size());
    const std::size_t n = encoding_.genotype_dimension();
    const auto count = Eigen::Index(genotypes.size() / n);
    // Scratch grows to the largest batch seen and is then reused.
    if (genotype_batch_.cols() < count) {
        genotype_batch_.resize(Eigen::Index(n), count);
        decision_batch_.resize(Eigen::Index(problem_.dimension()), count);
    }
    for (Eigen::Index j = 0; j < count; ++j)
        load_genotype(genotypes.data() + std::size_t(j) * n, {genotype_batch_.col(j).data(), n});
    MatrixOut decoded = decision_batch_.leftCols(count);
    encoding_.decode_batch(genotype_batch_.leftCols(count), decoded);
    pagmo::vector_double f(static_cast<std::size_t>(count));
    problem_.evaluate_batch(decision_batch_.leftCols(count), f);
    evaluations_->fetch_add(std::uint64_t(count), std::memory_order_relaxed);
    return f;
}

std::pair<pagmo::vector_double, pagmo::vector_double> StarlingUdp::get_bounds() const {
    if (encoding_.empty()) return {{0.0}, {1.0}};
    const Bounds& box = encoding_.genotype_bounds();
    return {pagmo::vector_double(box.lower.data(), box.lower.data() + box.lower.size()),
            pagmo::vector_double(box.upper.data(), box.upper.data() + box.upper.size())};
}

std::string StarlingUdp::get_name() const {
    if (problem_.empty()) return "starling (empty)";
    return fmt::format("starling {} via {}", problem_.name(), encoding_.name());
}

std::string StarlingUdp::get_extra_info() const {
    if (problem_.empty()) return "";
    return fmt::format(
        "\tProblem: {} ({} decision values)\n\tEncoding: {} ({} genotype values; "
        "repair: {})\n\tEvaluations: {}\n",
        problem_.name(), problem_.dimension(), encoding_.name(), encoding_.genotype_dimension(),
        encoding_.repair_rule(), evaluations());
}

std::uint64_t StarlingUdp::evaluations() const {
    return evaluations_ ? evaluations_->load(std::memory_order_relaxed) : 0;
}

Vector StarlingUdp::decode(const pagmo::vector_double& genotype) const {
    if (genotype.size() != encoding_.genotype_dimension())
        throw Error(fmt::format("StarlingUdp '{}': decode() got {} values, expected {}", get_name(),
                                genotype.size(), encoding_.genotype_dimension()));
    Vector g(Eigen::Index(genotype.size())), x(Eigen::Index(problem_.dimension()));
    load_genotype(genotype.data(), as_span(g));
    encoding_.decode(as_span(g), as_span(x));
    return x;
}

}  // namespace starling::pagmo_bridge
