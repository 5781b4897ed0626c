#include "starling/problems/functions.hpp"
#include "starling/core/vector_math.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace starling::problems {

namespace {
constexpr double pi = std::numbers::pi;

double square(double v) {
    return v * v;
}
}  // namespace

double Sphere::operator()(std::span<const double> z) const {
    double sum = 0.0;
    for (double v : z)
        sum += v * v;
    return sum;
}

Ellipsoid::Ellipsoid(std::size_t dimension)
    : UniformOptimum(dimension, 0.0, 0.0), weights_(dimension) {
    const double last = double(dimension - 1);  // dimension >= 2 (checked by Benchmark)
    for (std::size_t i = 0; i < dimension; ++i)
        weights_[i] = vector_math::pow(10.0, 6.0 * double(i) / (last > 0 ? last : 1.0));
}

double Ellipsoid::operator()(std::span<const double> z) const {
    double sum = 0.0;
    for (std::size_t i = 0; i < z.size(); ++i)
        sum += weights_[i] * z[i] * z[i];
    return sum;
}

double Rosenbrock::operator()(std::span<const double> z) const {
    double sum = 0.0;
    for (std::size_t i = 0; i + 1 < z.size(); ++i)
        sum += 100.0 * square(z[i + 1] - z[i] * z[i]) + square(1.0 - z[i]);
    return sum;
}

double Rastrigin::operator()(std::span<const double> z) const {
    double sum = 10.0 * double(z.size());
    for (double v : z)
        sum += v * v - 10.0 * vector_math::cos(2.0 * pi * v);
    return sum;
}

double Ackley::operator()(std::span<const double> z) const {
    double squares = 0.0;
    double cosines = 0.0;
    for (double v : z) {
        squares += v * v;
        cosines += vector_math::cos(2.0 * pi * v);
    }
    const double n = double(z.size());
    return -20.0 * vector_math::exp(-0.2 * std::sqrt(squares / n)) - vector_math::exp(cosines / n) +
           20.0 + std::numbers::e;
}

Griewank::Griewank(std::size_t dimension)
    : UniformOptimum(dimension, 0.0, 0.0), inverse_sqrt_index_(dimension) {
    for (std::size_t i = 0; i < dimension; ++i)
        inverse_sqrt_index_[i] = 1.0 / std::sqrt(double(i + 1));
}

double Griewank::operator()(std::span<const double> z) const {
    double squares = 0.0;
    double product = 1.0;
    for (std::size_t i = 0; i < z.size(); ++i) {
        squares += z[i] * z[i];
        product *= vector_math::cos(z[i] * inverse_sqrt_index_[i]);
    }
    return 1.0 + squares / 4000.0 - product;
}

double Schwefel::operator()(std::span<const double> z) const {
    double sum = 0.0;
    double penalty = 0.0;
    for (double v : z) {
        const double inside = std::clamp(v, -half_width, half_width);
        sum += inside * vector_math::sin(std::sqrt(std::abs(inside)));
        penalty += square(v - inside);
    }
    return constant * double(z.size()) - sum + penalty;
}

double Levy::operator()(std::span<const double> z) const {
    const std::size_t n = z.size();
    auto w = [&](std::size_t i) { return 1.0 + (z[i] - 1.0) / 4.0; };
    double sum = square(vector_math::sin(pi * w(0)));
    for (std::size_t i = 0; i + 1 < n; ++i)
        sum += square(w(i) - 1.0) * (1.0 + 10.0 * square(vector_math::sin(pi * w(i) + 1.0)));
    const double last = w(n - 1);
    return sum + square(last - 1.0) * (1.0 + square(vector_math::sin(2.0 * pi * last)));
}

double Zakharov::operator()(std::span<const double> z) const {
    double squares = 0.0;
    double weighted = 0.0;
    for (std::size_t i = 0; i < z.size(); ++i) {
        squares += z[i] * z[i];
        weighted += 0.5 * double(i + 1) * z[i];
    }
    const double weighted2 = weighted * weighted;
    return squares + weighted2 + weighted2 * weighted2;
}

double StyblinskiTang::operator()(std::span<const double> z) const {
    double sum = 0.0;
    for (double v : z) {
        const double v2 = v * v;
        sum += v2 * v2 - 16.0 * v2 + 5.0 * v;
    }
    return 0.5 * sum;
}

}  // namespace starling::problems
