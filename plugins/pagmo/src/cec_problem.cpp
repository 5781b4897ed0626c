#include "starling/pagmo/cec_problem.hpp"

#include "starling/pagmo/isa_guard.hpp"

#include "starling/core/error.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <pagmo/problem.hpp>
#include <pagmo/problems/cec2013.hpp>
#include <pagmo/problems/cec2014.hpp>

#include <algorithm>

namespace starling::pagmo_bridge {

const CecSuiteInfo& cec_suite_info(CecSuite suite) {
    // The dimensions pagmo ships shift/rotation data for (its constructors reject the others).
    static const CecSuiteInfo cec2013{
        CecSuite::cec2013, "cec2013", 28, {2, 5, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100}};
    static const CecSuiteInfo cec2014{CecSuite::cec2014, "cec2014", 30, {2, 10, 20, 30, 50, 100}};
    return suite == CecSuite::cec2013 ? cec2013 : cec2014;
}

double cec_optimum_value(CecSuite suite, unsigned id) {
    if (suite == CecSuite::cec2014) return 100.0 * id;
    // CEC2013: -1400 ... -100 for f1-f14, then 100 ... 1400 for f15-f28 (no function has 0).
    return id <= 14 ? -1500.0 + 100.0 * id : 100.0 * (id - 14);
}

CecProblem::CecProblem(CecSuite suite, unsigned id, std::size_t dimension)
    : suite_(suite), id_(id), optimum_value_(cec_optimum_value(suite, id)) {
    const CecSuiteInfo& info = cec_suite_info(suite);
    if (id < 1 || id > info.functions)
        throw Error(
            fmt::format("{} has functions f1 to f{}, not f{}", info.prefix, info.functions, id));
    if (std::find(info.dimensions.begin(), info.dimensions.end(), dimension) ==
        info.dimensions.end())
        throw ConfigError(
            {"", "dimension"},
            fmt::format("{}-f{} is defined (pagmo has its shift and rotation data) "
                        "for dimension {} only, got {}",
                        info.prefix, id, fmt::join(info.dimensions, ", "), dimension));
    if (suite == CecSuite::cec2014) {
        pagmo::cec2014 udp(id, unsigned(dimension));
        const auto& shift = udp.get_origin_shift();
        Vector location(static_cast<Eigen::Index>(dimension));
        for (std::size_t i = 0; i < dimension; ++i)
            location[Eigen::Index(i)] = shift[i];
        optimum_location_ = location;
        problem_ = std::make_unique<pagmo::problem>(std::move(udp));
    } else {
        problem_ = std::make_unique<pagmo::problem>(pagmo::cec2013(id, unsigned(dimension)));
    }
    const auto [lower, upper] = problem_->get_bounds();
    bounds_ = Bounds(Eigen::Map<const Vector>(lower.data(), Eigen::Index(lower.size())),
                     Eigen::Map<const Vector>(upper.data(), Eigen::Index(upper.size())));
    input_.resize(dimension);
}

CecProblem::CecProblem(const CecProblem& other)
    : suite_(other.suite_),
      id_(other.id_),
      bounds_(other.bounds_),
      optimum_value_(other.optimum_value_),
      optimum_location_(other.optimum_location_),
      problem_(std::make_unique<pagmo::problem>(*other.problem_)),
      input_(other.input_) {}

CecProblem::CecProblem(CecProblem&&) noexcept = default;

CecProblem& CecProblem::operator=(const CecProblem& other) {
    if (this != &other) *this = CecProblem(other);
    return *this;
}

CecProblem& CecProblem::operator=(CecProblem&&) noexcept = default;
CecProblem::~CecProblem() = default;

std::string CecProblem::name() const {
    return fmt::format("{}-f{}", cec_suite_info(suite_).prefix, id_);
}

double CecProblem::evaluate(std::span<const double> x) const {
    std::copy(x.begin(), x.end(), input_.begin());
    return problem_->fitness(input_)[0];
}

Evaluation CecProblem::terms(std::span<const double> x) const {
    const double f = evaluate(x);
    return Evaluation{f, true, {{"error", f - optimum_value_}}};
}

std::optional<KnownOptimum> CecProblem::known_optimum() const {
    return KnownOptimum{optimum_value_, optimum_location_};
}

nlohmann::json CecProblem::metadata() const {
    return {
        {"function", name()},
        {"suite", cec_suite_info(suite_).prefix},
        {"dimension", dimension()},
        {"box", {bounds_.lower[0], bounds_.upper[0]}},
        {"optimum_value", optimum_value_},
        {"source", "pagmo " + std::string(PAGMO_VERSION) + " (official CEC shift/rotation data)"}};
}

}  // namespace starling::pagmo_bridge
