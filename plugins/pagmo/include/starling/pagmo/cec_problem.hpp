#pragma once
// pagmo's CEC2013 (28 functions) and CEC2014 (30 functions) benchmark suites as starling
// problems, with the official shift and rotation data that pagmo ships. Registered as
// cec2013-f1 ... cec2013-f28 and cec2014-f1 ... cec2014-f30, each with a `dimension` parameter.
//
//   CecProblem p(CecSuite::cec2014, 5, 10);   // CEC2014 f5 at D = 10
//   p.evaluate(x);                            // f(x); f* = 500 for this function
//   p.terms(x);                               // {"error": f(x) - f*}
//
// The box is [-100, 100]^D. The known optimum value is the suite's bias: 100 i for CEC2014 fi;
// -1400, -1300, ..., -100 for CEC2013 f1-f14 and 100, ..., 1400 for f15-f28. The optimum's
// location is the first shift vector for CEC2014 (pagmo exposes it); pagmo does not expose
// CEC2013's, so that suite reports the value only.
//
// Each evaluation goes through pagmo's fitness(), which returns a fresh std::vector: one small
// allocation per evaluation that pagmo's interface does not let us avoid. The input copy reuses
// a scratch vector.

#include "starling/core/problem.hpp"

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace pagmo {
class problem;
}

namespace starling::pagmo_bridge {

enum class CecSuite { cec2013, cec2014 };

struct CecSuiteInfo {
    CecSuite suite;
    std::string prefix;                   // "cec2014"
    unsigned functions;                   // how many: 28 or 30
    std::vector<std::size_t> dimensions;  // the dimensions pagmo has data for
};
const CecSuiteInfo& cec_suite_info(CecSuite suite);
// The suite's f* for function `id` (1-based).
double cec_optimum_value(CecSuite suite, unsigned id);

class CecProblem {
  public:
    // Throws starling::ConfigError (key "dimension") when pagmo has no data for the dimension.
    CecProblem(CecSuite suite, unsigned id, std::size_t dimension);
    CecProblem(const CecProblem& other);
    CecProblem(CecProblem&&) noexcept;
    CecProblem& operator=(const CecProblem& other);
    CecProblem& operator=(CecProblem&&) noexcept;
    ~CecProblem();

    std::string name() const;
    std::size_t dimension() const { return bounds_.size(); }
    const Bounds& bounds() const { return bounds_; }
    double evaluate(std::span<const double> x) const;
    Evaluation terms(std::span<const double> x) const;
    std::optional<KnownOptimum> known_optimum() const;
    nlohmann::json metadata() const;

  private:
    CecSuite suite_;
    unsigned id_;
    Bounds bounds_;
    double optimum_value_;
    std::optional<Vector> optimum_location_;
    std::unique_ptr<pagmo::problem> problem_;
    mutable std::vector<double> input_;
};

}  // namespace starling::pagmo_bridge
