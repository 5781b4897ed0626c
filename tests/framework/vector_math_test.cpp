// The vector sines, cosines and arc tangents: every vector width this processor runs gives the same
// bits as the scalar function (so a run's numbers do not depend on the machine's vector units),
// close to glibc's, for every count (the padded tails) and for the special values.
#include "starling/core/vector_math.hpp"
#include "starling/core/error.hpp"
#include "starling/core/random.hpp"

#include <sleef.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

using namespace starling;
namespace vm = starling::vector_math;

namespace {

std::vector<double> test_angles() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    std::vector<double> angles = {0.0,
                                  -0.0,
                                  std::numbers::pi / 2,
                                  -std::numbers::pi,
                                  std::numbers::pi / 4,
                                  1e-300,
                                  std::numeric_limits<double>::denorm_min(),
                                  1e6,
                                  -3.5e15,
                                  1e300,
                                  inf,
                                  -inf,
                                  std::numeric_limits<double>::quiet_NaN()};
    Random random(2026);
    for (int i = 0; i < 20000; ++i)
        angles.push_back(random.uniform(-10.0, 10.0));
    for (int i = 0; i < 2000; ++i)
        angles.push_back(random.uniform(-1e5, 1e5));
    return angles;
}

// Distance in units in the last place between two finite doubles of the same sign region.
std::int64_t ulps(double a, double b) {
    auto key = [](double v) {
        const auto bits = std::bit_cast<std::int64_t>(v);
        return bits < 0 ? std::numeric_limits<std::int64_t>::min() - bits : bits;
    };
    const std::int64_t d = key(a) - key(b);
    return d < 0 ? -d : d;
}

bool same_bits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) ||
           (std::isnan(a) && std::isnan(b));
}

}  // namespace

TEST_CASE("vector sincos: every width gives the scalar function's bits", "[vector_math]") {
    const std::vector<double> angles = test_angles();
    const std::size_t n = angles.size();
    std::vector<double> s1(n), c1(n);
    vm::sincos(vm::Width::scalar, angles, s1, c1);
    const auto widths = vm::available_widths();
    REQUIRE(widths.front() == vm::Width::scalar);
    for (vm::Width w : widths) {
        INFO("width " << vm::name(w));
        std::vector<double> s(n), c(n);
        vm::sincos(w, angles, s, c);
        std::size_t differing = 0;
        for (std::size_t i = 0; i < n; ++i)
            if (!same_bits(s[i], s1[i]) || !same_bits(c[i], c1[i])) ++differing;
        CHECK(differing == 0);
    }
    // The default entry point uses the widest of them (unless the environment names another).
    if (std::getenv("STARLING_VECTOR_WIDTH") == nullptr)
        CHECK(vm::selected_width() == widths.back());
    std::vector<double> s(n), c(n);
    vm::sincos(angles, s, c);
    for (std::size_t i = 0; i < n; ++i)
        REQUIRE((same_bits(s[i], s1[i]) && same_bits(c[i], c1[i])));
}

TEST_CASE("vector sincos: every count, tails included, leaves the rest untouched",
          "[vector_math]") {
    const std::vector<double> all = test_angles();
    for (vm::Width w : vm::available_widths()) {
        for (std::size_t count = 0; count <= 37; ++count) {
            INFO("width " << vm::name(w) << ", count " << count);
            const std::span<const double> angles(all.data() + 13, count);
            std::vector<double> s(count + 1, -7.0), c(count + 1, -7.0);
            vm::sincos(w, angles, std::span(s.data(), count), std::span(c.data(), count));
            for (std::size_t i = 0; i < count; ++i) {
                REQUIRE(ulps(s[i], std::sin(angles[i])) <= 2);
                REQUIRE(ulps(c[i], std::cos(angles[i])) <= 2);
            }
            CHECK(s[count] == -7.0);  // one past the end is not written
            CHECK(c[count] == -7.0);
        }
    }
}

TEST_CASE("vector sincos: accuracy and special values", "[vector_math]") {
    const std::vector<double> angles = test_angles();
    const std::size_t n = angles.size();
    std::vector<double> s(n), c(n);
    vm::sincos(angles, s, c);
    std::int64_t worst = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(angles[i])) {
            CHECK(std::isnan(s[i]));
            CHECK(std::isnan(c[i]));
            continue;
        }
        worst = std::max({worst, ulps(s[i], std::sin(angles[i])), ulps(c[i], std::cos(angles[i]))});
    }
    // SLEEF's u10 functions are within 1 ulp of the exact value, glibc's within 1 too.
    CHECK(worst <= 2);
    CHECK(std::bit_cast<std::uint64_t>(s[1]) == std::bit_cast<std::uint64_t>(-0.0));  // sin(-0)
    CHECK(c[0] == 1.0);
    CHECK(s[5] == 1e-300);
}

TEST_CASE("vector sincos: mismatched sizes and missing units are refused", "[vector_math]") {
    std::vector<double> angles(5, 0.5), s(5), c(4);
    CHECK_THROWS_AS(vm::sincos(angles, s, c), Error);
    CHECK_THROWS_WITH(vm::sincos(vm::Width::scalar, angles, s, c),
                      Catch::Contains("sincos: arrays of different sizes (5, 5, 5, 4)"));
    c.resize(5);
    const auto widths = vm::available_widths();
    for (vm::Width w : {vm::Width::sse2, vm::Width::avx, vm::Width::avx512})
        if (std::find(widths.begin(), widths.end(), w) == widths.end())
            CHECK_THROWS_WITH(vm::sincos(w, angles, s, c),
                              Catch::Contains("no " + std::string(vm::name(w))));
}

TEST_CASE("vector atan2: every width gives the scalar function's bits, close to glibc's",
          "[vector_math]") {
    constexpr double inf = std::numeric_limits<double>::infinity();
    std::vector<double> y = {0.0, -0.0, 0.0, -0.0, 1.0, -1.0, inf, -inf, inf, 1e-300, 3.0, 0.0};
    std::vector<double> x = {0.0, 0.0, -0.0, -0.0, 0.0, 0.0, 1.0, inf, -inf, 1e300, -1e-310, 5.0};
    const std::size_t specials = y.size();
    Random random(17);
    for (int i = 0; i < 20000; ++i) {
        // Mostly the cost model's use, a rise over a horizontal length, of every sign and scale.
        y.push_back(random.uniform(-1.0, 1.0) * std::pow(10.0, random.uniform(-8.0, 8.0)));
        x.push_back(random.uniform(-1.0, 1.0) * std::pow(10.0, random.uniform(-8.0, 8.0)));
    }
    const std::size_t n = y.size();
    std::vector<double> reference(n);
    vm::atan2(vm::Width::scalar, y, x, reference);
    for (vm::Width w : vm::available_widths()) {
        for (std::size_t count :
             {n, std::size_t(0), std::size_t(1), std::size_t(3), std::size_t(7), std::size_t(9)}) {
            INFO("width " << vm::name(w) << ", count " << count);
            std::vector<double> out(count + 1, -7.0);
            vm::atan2(w, std::span(y.data(), count), std::span(x.data(), count),
                      std::span(out.data(), count));
            for (std::size_t i = 0; i < count; ++i)
                REQUIRE(same_bits(out[i], reference[i]));
            CHECK(out[count] == -7.0);
        }
    }
    std::vector<double> out(n);
    vm::atan2(y, x, out);
    std::int64_t worst = 0;
    for (std::size_t i = 0; i < n; ++i) {
        INFO("atan2(" << y[i] << ", " << x[i] << ")");
        REQUIRE(same_bits(out[i], reference[i]));
        if (i < specials)
            REQUIRE(same_bits(out[i], std::atan2(y[i], x[i])));  // signs, infinities
        else
            worst = std::max(worst, ulps(out[i], std::atan2(y[i], x[i])));
    }
    CHECK(worst <= 2);
    std::vector<double> shorter(3);
    CHECK_THROWS_WITH(vm::atan2(y, x, shorter),
                      Catch::Contains("atan2: arrays of different sizes"));
}

TEST_CASE("vector log and pow: every width gives the one-value functions' bits", "[vector_math]") {
    constexpr double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double tiny = std::numeric_limits<double>::denorm_min();
    // log: QPSO takes it of uniform draws in (0, 1]; the specials are its edges.
    std::vector<double> x = {1.0, 0.0, -0.0, -1.0, inf, -inf, nan, tiny, 1e-300, 1e300, 0.5};
    // pow: GA's crossover and mutation raise numbers in [0, 2] to powers like -(eta + 1) and
    // 1 / (eta + 1); the specials are IEEE's edge cases.
    std::vector<double> base = {0.0, -0.0, 1.0, -1.0, 2.0, -2.0, inf, 0.5, nan, 1.0, tiny, -8.0};
    std::vector<double> power = {-16.0, 3.0,  nan, inf, 0.0625, 0.5,
                                 -1.0,  -inf, 1.0, 0.0, -16.0,  1.0 / 3.0};
    Random random(99);
    for (int i = 0; i < 20000; ++i) {
        x.push_back(i % 2 ? random.uniform_open_zero()
                          : random.uniform(0.0, 1.0) * std::pow(10.0, random.uniform(-30, 30)));
        base.push_back(random.uniform(0.0, 2.0));
        power.push_back(i % 3 == 0 ? -(random.uniform(0.0, 30.0) + 1.0)
                                   : random.uniform(-5.0, 5.0));
    }
    std::vector<double> logs(x.size()), powers(base.size());
    for (std::size_t i = 0; i < x.size(); ++i)
        logs[i] = vm::log(x[i]);
    for (std::size_t i = 0; i < base.size(); ++i)
        powers[i] = vm::pow(base[i], power[i]);
    for (vm::Width w : vm::available_widths()) {
        for (std::size_t count : {x.size(), std::size_t(0), std::size_t(1), std::size_t(2),
                                  std::size_t(5), std::size_t(7), std::size_t(11)}) {
            INFO("width " << vm::name(w) << ", count " << count);
            std::vector<double> out(count + 1, -7.0), out_pow(count + 1, -7.0);
            vm::log(w, std::span(x.data(), count), std::span(out.data(), count));
            vm::pow(w, std::span(base.data(), count), std::span(power.data(), count),
                    std::span(out_pow.data(), count));
            for (std::size_t i = 0; i < count; ++i) {
                REQUIRE(same_bits(out[i], logs[i]));
                REQUIRE(same_bits(out_pow[i], powers[i]));
            }
            CHECK(out[count] == -7.0);  // one past the end is not written
            CHECK(out_pow[count] == -7.0);
        }
    }
    std::vector<double> out(x.size()), out_pow(base.size());
    vm::log(x, out);
    vm::pow(base, power, out_pow);
    std::int64_t worst = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        INFO("log(" << x[i] << "), pow(" << base[i] << ", " << power[i] << ")");
        REQUIRE(same_bits(out[i], logs[i]));
        REQUIRE(same_bits(out_pow[i], powers[i]));
        if (i < 12) {  // infinities, NaNs, signed zeros as IEEE 754 and glibc have them
            if (i < 11) REQUIRE(same_bits(out[i], std::log(x[i])));
            REQUIRE(same_bits(out_pow[i], std::pow(base[i], power[i])));
        } else if (std::isfinite(out_pow[i]) && out_pow[i] != 0.0) {
            worst = std::max({worst, ulps(out[i], std::log(x[i])),
                              ulps(out_pow[i], std::pow(base[i], power[i]))});
        }
    }
    CHECK(worst <= 2);
    std::vector<double> shorter(3);
    CHECK_THROWS_WITH(vm::log(x, shorter), Catch::Contains("log: arrays of different sizes"));
    CHECK_THROWS_WITH(vm::pow(base, shorter, out_pow),
                      Catch::Contains("pow: arrays of different sizes"));
}

TEST_CASE("the one-value functions give SLEEF's portable functions' bits", "[vector_math]") {
    // On x86-64 they compute in an SSE2 lane; a run's numbers must be those of the portable
    // functions, as before and on every other processor.
    constexpr double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double tiny = std::numeric_limits<double>::denorm_min();
    std::vector<double> x = {0.0,   -0.0,   1.0,   -1.0,   0.5,   -0.5,
                             inf,   -inf,   nan,   tiny,   -tiny, 1e-300,
                             1e300, -1e300, 710.0, -745.0, 1e22,  std::numbers::pi};
    std::vector<double> y = {0.0, -0.0, 1.0,        -1.0,  2.0,  0.5,  inf, -inf, nan,
                             3.0, -3.0, 1.0 / 21.0, -21.0, 0.25, 1e-3, 7.0, -0.5, 1.0};
    Random random(2026);
    for (int i = 0; i < 30000; ++i) {
        const double scale = std::pow(10.0, random.uniform(-12.0, 12.0));
        x.push_back(random.uniform(-1.0, 1.0) * (i % 4 == 0 ? scale : 10.0));
        y.push_back(i % 3 == 0 ? random.uniform(-30.0, 30.0) : random.uniform(-1.0, 1.0) * scale);
    }
    std::size_t differences = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double a = x[i], b = y[i];
        const double base = std::abs(a);  // pow of a negative base is NaN unless b is whole
        const std::pair<double, double> pairs[] = {
            {vm::atan2(a, b), Sleef_cinz_atan2d1_u10purec(a, b)},
            {vm::asin(a), Sleef_cinz_asind1_u10purec(a)},
            {vm::sin(a), Sleef_cinz_sind1_u10purec(a)},
            {vm::cos(a), Sleef_cinz_cosd1_u10purec(a)},
            {vm::tan(a), Sleef_cinz_tand1_u10purec(a)},
            {vm::exp(a), Sleef_cinz_expd1_u10purec(a)},
            {vm::log(base), Sleef_cinz_logd1_u10purec(base)},
            {vm::log1p(a), Sleef_cinz_log1pd1_u10purec(a)},
            {vm::pow(base, b), Sleef_cinz_powd1_u10purec(base, b)},
            {vm::pow(a, b), Sleef_cinz_powd1_u10purec(a, b)},
        };
        for (const auto& [here, portable] : pairs)
            differences += !same_bits(here, portable);
    }
    CHECK(differences == 0);
}
