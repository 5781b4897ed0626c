#pragma once
// The benchmark functions themselves, as plain mathematics on a point z: no box checks, no
// shift, no rotation (benchmark.hpp adds those). docs/problems.md gives every formula.
//
// A function is a small class that satisfies BenchmarkFunction:
//   static constexpr FunctionInfo info;       its name, one-line summary, usual box, dimension
//   limit explicit F(std::size_t dimension);        precomputes what depends only on the dimension
//   double operator()(span z) const;          f(z), allocation-free
//   double optimum_value() const;             f*
//   Vector optimum_location() const;          x* (where f(x*) = f*), in the function's own frame
// Adding a function: write such a class here and in functions.cpp, then one line in
// src/register.cpp.

#include "starling/core/types.hpp"

#include <concepts>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace starling::problems {

struct FunctionInfo {
    std::string_view name;     // the registered problem name
    std::string_view summary;  // one line for `starling list`
    double lower = 0.0;        // the usual search box, the same in every coordinate
    double upper = 0.0;
    std::size_t min_dimension = 1;
};

template <class F>
concept BenchmarkFunction = std::constructible_from<F, std::size_t> &&
    requires(const F& f, std::span<const double> z) {
    { F::info } -> std::convertible_to<FunctionInfo>;
    { f(z) } -> std::convertible_to<double>;
    { f.optimum_value() } -> std::convertible_to<double>;
    { f.optimum_location() } -> std::convertible_to<Vector>;
};

// Functions whose optimum is the same value c in every coordinate share this part.
class UniformOptimum {
  public:
    UniformOptimum(std::size_t dimension, double coordinate, double value)
        : dimension_(dimension), coordinate_(coordinate), value_(value) {}
    std::size_t dimension() const { return dimension_; }
    double optimum_value() const { return value_; }
    Vector optimum_location() const {
        return Vector::Constant(Eigen::Index(dimension_), coordinate_);
    }

  private:
    std::size_t dimension_;
    double coordinate_;
    double value_;
};

class Sphere : public UniformOptimum {
  public:
    static constexpr FunctionInfo info{
        "sphere", "sum of squares: sum x_i^2; box [-100, 100]^D; f* = 0 at 0", -100.0, 100.0, 1};
    explicit Sphere(std::size_t dimension) : UniformOptimum(dimension, 0.0, 0.0) {}
    double operator()(std::span<const double> z) const;
};

class Ellipsoid : public UniformOptimum {
  public:
    static constexpr FunctionInfo info{
        "ellipsoid",
        "high-conditioned elliptic: sum 10^(6 (i-1)/(D-1)) x_i^2 (condition 1e6); box [-100, "
        "100]^D; f* = 0 at 0; D >= 2",
        -100.0, 100.0, 2};
    explicit Ellipsoid(std::size_t dimension);
    double operator()(std::span<const double> z) const;

  private:
    std::vector<double> weights_;  // 10^(6 i/(D-1)), i = 0..D-1: pow() once, not per evaluation
};

class Rosenbrock : public UniformOptimum {
  public:
    static constexpr FunctionInfo info{
        "rosenbrock",
        "Rosenbrock's valley: sum_{i<D} 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2; box [-30, 30]^D; "
        "f* = 0 at (1, ..., 1); D >= 2",
        -30.0, 30.0, 2};
    explicit Rosenbrock(std::size_t dimension) : UniformOptimum(dimension, 1.0, 0.0) {}
    double operator()(std::span<const double> z) const;
};

class Rastrigin : public UniformOptimum {
  public:
    static constexpr FunctionInfo info{
        "rastrigin",
        "Rastrigin: 10 D + sum x_i^2 - 10 cos(2 pi x_i); box [-5.12, 5.12]^D; f* = 0 at 0", -5.12,
        5.12, 1};
    explicit Rastrigin(std::size_t dimension) : UniformOptimum(dimension, 0.0, 0.0) {}
    double operator()(std::span<const double> z) const;
};

class Ackley : public UniformOptimum {
  public:
    static constexpr FunctionInfo info{
        "ackley",
        "Ackley: -20 exp(-0.2 sqrt(mean x_i^2)) - exp(mean cos(2 pi x_i)) + 20 + e; box "
        "[-32.768, 32.768]^D; f* = 0 at 0",
        -32.768, 32.768, 1};
    explicit Ackley(std::size_t dimension) : UniformOptimum(dimension, 0.0, 0.0) {}
    double operator()(std::span<const double> z) const;
};

class Griewank : public UniformOptimum {
  public:
    static constexpr FunctionInfo info{
        "griewank",
        "Griewank: 1 + sum x_i^2 / 4000 - prod cos(x_i / sqrt(i)); box [-600, 600]^D; f* = 0 "
        "at 0",
        -600.0, 600.0, 1};
    explicit Griewank(std::size_t dimension);
    double operator()(std::span<const double> z) const;

  private:
    std::vector<double> inverse_sqrt_index_;  // 1/sqrt(i), i = 1..D
};

// Schwefel 2.26 with the customary constant 418.9829, which is the per-coordinate peak
// 418.98288727... rounded, so f* is not 0 but 1.2728e-5 D.
//
// z_i sin(sqrt|z_i|) grows without bound outside [-500, 500], so a shifted or rotated copy
// would have points better than its optimum inside the box. Outside [-500, 500] a coordinate
// therefore counts as its value clamped to the interval plus (excess)^2. Inside the box (every
// point of the unshifted, unrotated problem) this changes nothing.
class Schwefel : public UniformOptimum {
  public:
    static constexpr double constant = 418.9829;
    // x* = the root of sin(sqrt x) + sqrt(x)/2 cos(sqrt x) near 421, and the peak x* sin(sqrt x*),
    // computed with mpmath at 40 digits (mp.findroot), rounded to double.
    static constexpr double optimum_coordinate = 420.96874635998202731;
    static constexpr double peak = 418.98288727243370627;
    static constexpr double half_width = 500.0;

    static constexpr FunctionInfo info{
        "schwefel",
        "Schwefel 2.26: 418.9829 D - sum x_i sin(sqrt|x_i|); box [-500, 500]^D; f* = 1.2728e-5 "
        "D at (420.9687, ..., 420.9687)",
        -500.0, 500.0, 1};
    explicit Schwefel(std::size_t dimension)
        : UniformOptimum(dimension, optimum_coordinate, double(dimension) * (constant - peak)) {}
    double operator()(std::span<const double> z) const;
};

class Levy : public UniformOptimum {
  public:
    static constexpr FunctionInfo info{
        "levy",
        "Levy: w_i = 1 + (x_i - 1)/4; sin^2(pi w_1) + sum_{i<D} (w_i - 1)^2 (1 + 10 sin^2(pi "
        "w_i + 1)) + (w_D - 1)^2 (1 + sin^2(2 pi w_D)); box [-10, 10]^D; f* = 0 at (1, ..., 1)",
        -10.0, 10.0, 1};
    explicit Levy(std::size_t dimension) : UniformOptimum(dimension, 1.0, 0.0) {}
    double operator()(std::span<const double> z) const;
};

class Zakharov : public UniformOptimum {
  public:
    static constexpr FunctionInfo info{
        "zakharov",
        "Zakharov: sum x_i^2 + s^2 + s^4 with s = sum i x_i / 2; box [-5, 10]^D; f* = 0 at 0", -5.0,
        10.0, 1};
    explicit Zakharov(std::size_t dimension) : UniformOptimum(dimension, 0.0, 0.0) {}
    double operator()(std::span<const double> z) const;
};

class StyblinskiTang : public UniformOptimum {
  public:
    // x* = the root of 4x^3 - 32x + 5 near -2.9 and (x*^4 - 16 x*^2 + 5 x*)/2, computed with
    // mpmath at 40 digits (mp.findroot), rounded to double.
    static constexpr double optimum_coordinate = -2.9035340277711770951;
    static constexpr double value_per_coordinate = -39.166165703771415464;

    static constexpr FunctionInfo info{
        "styblinski-tang",
        "Styblinski-Tang: sum (x_i^4 - 16 x_i^2 + 5 x_i) / 2; box [-5, 5]^D; f* = -39.16617 D at "
        "(-2.903534, ..., -2.903534)",
        -5.0, 5.0, 1};
    explicit StyblinskiTang(std::size_t dimension)
        : UniformOptimum(dimension, optimum_coordinate, double(dimension) * value_per_coordinate) {}
    double operator()(std::span<const double> z) const;
};

}  // namespace starling::problems
