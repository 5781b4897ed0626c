// The ten benchmark functions: value at the known optimum, at hand-checked points, and their
// dimension limits.

#include "starling/problems/functions.hpp"
#include "starling/core/error.hpp"
#include "starling/core/registry.hpp"
#include "starling/problems/benchmark.hpp"
#include "starling/problems/register.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace starling;
using namespace starling::problems;

namespace {

template <class F>
double value_at(std::vector<double> x) {
    const Benchmark<F> problem(BenchmarkOptions{x.size()});
    return problem.evaluate(x);
}

AnyProblem make(const Registry& registry, const std::string& name, std::int64_t dimension) {
    const ProblemEntry& entry = registry.problem(name);
    const ParameterSet p = resolve_parameters(entry.info, {{"dimension", dimension}}, {"test", ""});
    return entry.make(p, {});
}

// Schwefel's value at x* is 418.9829 D minus a sum of D terms of about 419: rounding leaves
// a few 1e-13 D of noise. Every other function is exact to 1e-12 at its optimum.
double optimum_margin(const std::string& name) {
    return name == "schwefel" ? 1e-10 : 1e-12;
}

const std::vector<std::string> all_functions = {
    "sphere",   "ellipsoid", "rosenbrock", "rastrigin", "ackley",
    "griewank", "schwefel",  "levy",       "zakharov",  "styblinski-tang"};

}  // namespace

TEST_CASE("every function takes its known optimum value at its known optimum") {
    Registry registry;
    register_components(registry);
    for (const std::string& name : all_functions) {
        for (std::int64_t dimension : {2, 10, 37}) {
            const AnyProblem problem = make(registry, name, dimension);
            const auto optimum = problem.known_optimum();
            REQUIRE(optimum);
            REQUIRE(optimum->location);
            const Vector& x = *optimum->location;
            CHECK(problem.bounds().contains(as_span(x)));
            INFO(name << " D=" << dimension);
            CHECK(problem.evaluate(as_span(x)) ==
                  Approx(optimum->value).margin(optimum_margin(name)));

            // And it is a minimum: a small step along any coordinate makes it worse.
            for (Eigen::Index i = 0; i < x.size(); ++i) {
                for (double step : {-1e-3, 1e-3}) {
                    Vector y = x;
                    y[i] += step;
                    CHECK(problem.evaluate(as_span(y)) > optimum->value);
                }
            }
        }
    }
}

TEST_CASE("the optimum values that are not zero match independent high-precision values") {
    // mpmath, 40 digits: x* = findroot(4x^3 - 32x + 5, -2.9), f*/D = (x*^4 - 16x*^2 + 5x*)/2.
    CHECK(StyblinskiTang(7).optimum_value() == Approx(7 * -39.16616570377141546).epsilon(1e-15));
    CHECK(StyblinskiTang(7).optimum_location()[3] == Approx(-2.903534027771177095).epsilon(1e-15));
    // mpmath: x* = findroot(sin(sqrt x) + sqrt(x)/2 cos(sqrt x), 420.97), f*/D = 418.9829 -
    // x* sin(sqrt x*) = 1.2727566293725213e-5.
    CHECK(Schwefel(4).optimum_value() == Approx(4 * 1.2727566293725213e-5).epsilon(1e-8));
    CHECK(Schwefel(4).optimum_location()[0] == Approx(420.96874635998202731).epsilon(1e-15));
}

TEST_CASE("values at hand-checked points") {
    SECTION("by hand") {
        CHECK(value_at<Sphere>({1, 2, 3}) == 14.0);
        // 10 * 2 + (1 - 10 cos 2pi) + (4 - 10 cos 4pi) = 20 - 9 - 6
        CHECK(value_at<Rastrigin>({1, 2}) == Approx(5.0).margin(1e-12));
        // weights 10^0, 10^3, 10^6 for D = 3
        CHECK(value_at<Ellipsoid>({1, 1, 1}) == Approx(1001001.0).epsilon(1e-15));
        // 100 (0 - 0)^2 + (1 - 0)^2
        CHECK(value_at<Rosenbrock>({0, 0}) == 1.0);
        // s = 0.5 + 1 = 1.5: 2 + 1.5^2 + 1.5^4 = 9.3125
        CHECK(value_at<Zakharov>({1, 1}) == Approx(9.3125).epsilon(1e-15));
        // (1 - 16 + 5)/2 per coordinate
        CHECK(value_at<StyblinskiTang>({1, 1}) == Approx(-10.0).epsilon(1e-15));
        // cos(0) = 1, so 1 + 0 - 1
        CHECK(value_at<Griewank>({0, 0, 0}) == 0.0);
        // w = 1 everywhere: every term is sin^2(pi) or has a factor (w - 1)^2 = 0
        CHECK(value_at<Levy>({1, 1, 1}) == Approx(0.0).margin(1e-30));
        // at 0 Ackley is -20 - e + 20 + e
        CHECK(value_at<Ackley>({0, 0}) == Approx(0.0).margin(1e-15));
    }
    SECTION("numpy, tests/problems/reference_values.py") {
        const std::vector<double> p = {0.5, -1.25, 2.0, 3.1};
        CHECK(value_at<Sphere>(p) == Approx(15.422500000000001).epsilon(1e-14));
        CHECK(value_at<Ellipsoid>(p) == Approx(9650156.5000000019).epsilon(1e-14));
        CHECK(value_at<Rosenbrock>(p) == Approx(331.453125).epsilon(1e-14));
        CHECK(value_at<Rastrigin>(p) == Approx(47.33233005625052).epsilon(1e-14));
        CHECK(value_at<Ackley>(p) == Approx(7.9896982306057769).epsilon(1e-14));
        CHECK(value_at<Griewank>(p) == Approx(0.99917799665961227).epsilon(1e-14));
        CHECK(value_at<Levy>(p) == Approx(2.9951780215608439).epsilon(1e-14));
        CHECK(value_at<Zakharov>(p) == Approx(4603.8800999999985).epsilon(1e-14));
        CHECK(value_at<StyblinskiTang>(p) == Approx(-57.076996874999999).epsilon(1e-14));
        CHECK(value_at<Schwefel>({100.0, -250.0, 420.0, 7.5}) ==
              Approx(1282.7177975178602).epsilon(1e-14));
    }
}

TEST_CASE("schwefel outside [-500, 500] counts the coordinate clamped plus (excess)^2") {
    // Needed once the function is shifted or rotated: without it points outside the box would
    // beat the optimum. numpy value from tests/problems/reference_values.py.
    const Schwefel f(2);
    const std::vector<double> z = {600.0, -420.0};
    CHECK(f(z) == Approx(11437.419476141245).epsilon(1e-14));
    // Far outside, it never beats the optimum.
    for (double v : {-1e4, -800.0, 501.0, 900.0, 1e5}) {
        const std::vector<double> far = {v, 420.96874635998202731};
        CHECK(f(far) > f.optimum_value());
    }
}

TEST_CASE("dimension limits are ConfigErrors naming 'dimension'") {
    auto expect_dimension_error = [](auto make_it) {
        try {
            make_it();
            FAIL("no error");
        } catch (const ConfigError& e) {
            CHECK(e.where().key == "dimension");
            CHECK_THAT(e.what(), Catch::Contains("dimension"));
        }
    };
    expect_dimension_error([] { Benchmark<Sphere>(BenchmarkOptions{0}); });
    expect_dimension_error([] { Benchmark<Rosenbrock>(BenchmarkOptions{1}); });
    expect_dimension_error([] { Benchmark<Ellipsoid>(BenchmarkOptions{1}); });
    expect_dimension_error([] { Benchmark<Levy>(BenchmarkOptions{max_dimension + 1}); });
    // The lowest dimensions that are allowed.
    CHECK(Benchmark<Sphere>(BenchmarkOptions{1}).dimension() == 1);
    CHECK(Benchmark<Rosenbrock>(BenchmarkOptions{2}).dimension() == 2);
    CHECK(value_at<Levy>({1.0}) == Approx(0.0).margin(1e-30));
}
