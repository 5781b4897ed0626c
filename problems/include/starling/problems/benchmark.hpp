#pragma once
// Benchmark<F>: a benchmark function (functions.hpp) as a starling Problem, on its usual box,
// optionally shifted and rotated (shift_rotation.hpp), with its known optimum and an "error"
// term f(x) - f* for reports.
//
//   problems::BenchmarkOptions options;
//   options.dimension = 30;
//   options.shift = problems::Shift::random;
//   AnyProblem p = problems::Benchmark<problems::Rastrigin>(options);

#include "starling/core/problem.hpp"
#include "starling/problems/functions.hpp"
#include "starling/problems/shift_rotation.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace starling::problems {

// Where the optimum goes: nowhere (the function's own x*), to a seeded random point in the
// central 80% of the box, or to a point the user gives.
enum class Shift { none, random, given };

struct BenchmarkOptions {
    std::size_t dimension = 10;
    Shift shift = Shift::none;
    std::uint64_t shift_seed = 1;  // Shift::random
    Vector optimum;                // Shift::given: the optimum's location, inside the box
    bool rotate = false;
    std::uint64_t rotation_seed = 1;
};

// Upper dimension limit shared by every function (lower limits are per function).
inline constexpr std::size_t max_dimension = 10000;

// Checks options against a function's limits and builds its shift/rotation. Throws
// starling::ConfigError naming the parameter at fault ("optimum", "rotation").
ShiftRotation make_shift_rotation(const FunctionInfo& info, const BenchmarkOptions& options,
                                  const Bounds& box, const Vector& native_optimum);
// The dimension, once checked against the function's limits (throws ConfigError "dimension").
std::size_t checked_dimension(const FunctionInfo& info, std::size_t dimension);
std::string to_string(Shift shift);

template <BenchmarkFunction F>
class Benchmark {
  public:
    explicit Benchmark(const BenchmarkOptions& options = {})
        : function_(checked_dimension(F::info, options.dimension)),
          box_(Bounds::uniform(options.dimension, F::info.lower, F::info.upper)),
          optimum_value_(function_.optimum_value()),
          placement_(make_shift_rotation(F::info, options, box_, function_.optimum_location())),
          options_(options) {}

    std::string name() const { return std::string(F::info.name); }
    std::size_t dimension() const { return box_.size(); }
    const Bounds& bounds() const { return box_; }

    double evaluate(std::span<const double> x) const {
        return placement_.is_identity() ? function_(x) : function_(placement_.apply(x));
    }
    Evaluation terms(std::span<const double> x) const {
        const double f = evaluate(x);
        return Evaluation{f, true, {{"error", f - optimum_value_}}};
    }
    std::optional<KnownOptimum> known_optimum() const {
        return KnownOptimum{optimum_value_, placement_.optimum()};
    }
    nlohmann::json metadata() const {
        nlohmann::json shift = {{"kind", to_string(options_.shift)}};
        if (options_.shift == Shift::random) shift["seed"] = options_.shift_seed;
        nlohmann::json rotation = {{"kind", options_.rotate ? "random" : "none"}};
        if (options_.rotate) rotation["seed"] = options_.rotation_seed;
        const Vector& o = placement_.optimum();
        return {{"function", name()},
                {"dimension", dimension()},
                {"box", {F::info.lower, F::info.upper}},
                {"shift", shift},
                {"rotation", rotation},
                {"optimum",
                 {{"value", optimum_value_},
                  {"location", std::vector<double>(o.data(), o.data() + o.size())}}}};
    }

    const F& function() const { return function_; }
    const ShiftRotation& shift_rotation() const { return placement_; }

  private:
    F function_;
    Bounds box_;
    double optimum_value_;
    ShiftRotation placement_;
    BenchmarkOptions options_;
};

}  // namespace starling::problems
