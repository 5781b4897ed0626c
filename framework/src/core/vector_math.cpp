#include "starling/core/vector_math.hpp"

#include "starling/core/error.hpp"
#include "vector_math_lanes.hpp"

#include <fmt/format.h>
#include <sleef.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace starling::vector_math {

#if STARLING_X86_VECTOR_MATH
namespace detail {
// In their own files, compiled for their instruction sets (framework/CMakeLists.txt).
void sincos_avx(const double* angles, double* sines, double* cosines, std::size_t count);
void sincos_avx512(const double* angles, double* sines, double* cosines, std::size_t count);
void atan2_avx(const double* y, const double* x, double* out, std::size_t count);
void atan2_avx512(const double* y, const double* x, double* out, std::size_t count);
void log_avx(const double* x, double* out, std::size_t count);
void log_avx512(const double* x, double* out, std::size_t count);
void pow_avx(const double* x, const double* y, double* out, std::size_t count);
void pow_avx512(const double* x, const double* y, double* out, std::size_t count);
}  // namespace detail
#endif

namespace {

struct Kernels {
    void (*sincos)(const double*, double*, double*, std::size_t);
    void (*atan2)(const double*, const double*, double*, std::size_t);
    void (*log)(const double*, double*, std::size_t);
    void (*pow)(const double*, const double*, double*, std::size_t);
};

void sincos_scalar(const double* angles, double* sines, double* cosines, std::size_t count) {
    detail::in_lanes<1>(angles, sines, cosines, count, [](const double* a, double* s, double* c) {
        const Sleef_double_2 r = Sleef_cinz_sincosd1_u10purec(*a);
        *s = r.x;
        *c = r.y;
    });
}

void atan2_scalar(const double* y, const double* x, double* out, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i)
        out[i] = Sleef_cinz_atan2d1_u10purec(y[i], x[i]);
}

void log_scalar(const double* x, double* out, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i)
        out[i] = Sleef_cinz_logd1_u10purec(x[i]);
}

void pow_scalar(const double* x, const double* y, double* out, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i)
        out[i] = Sleef_cinz_powd1_u10purec(x[i], y[i]);
}

#if STARLING_X86_VECTOR_MATH
// SSE2 is part of x86-64 itself: no flags needed.
void sincos_sse2(const double* angles, double* sines, double* cosines, std::size_t count) {
    detail::in_lanes<2>(angles, sines, cosines, count, [](const double* a, double* s, double* c) {
        const Sleef___m128d_2 r = Sleef_cinz_sincosd2_u10sse2(_mm_loadu_pd(a));
        _mm_storeu_pd(s, r.x);
        _mm_storeu_pd(c, r.y);
    });
}

void atan2_sse2(const double* y, const double* x, double* out, std::size_t count) {
    detail::in_lanes_binary<2>(y, x, out, count, [](const double* a, const double* b, double* c) {
        _mm_storeu_pd(c, Sleef_cinz_atan2d2_u10sse2(_mm_loadu_pd(a), _mm_loadu_pd(b)));
    });
}

void log_sse2(const double* x, double* out, std::size_t count) {
    detail::in_lanes_unary<2>(x, out, count, [](const double* a, double* b) {
        _mm_storeu_pd(b, Sleef_cinz_logd2_u10sse2(_mm_loadu_pd(a)));
    });
}

void pow_sse2(const double* x, const double* y, double* out, std::size_t count) {
    detail::in_lanes_binary<2>(x, y, out, count, [](const double* a, const double* b, double* c) {
        _mm_storeu_pd(c, Sleef_cinz_powd2_u10sse2(_mm_loadu_pd(a), _mm_loadu_pd(b)));
    });
}
#endif

bool runs(Width width) {
#if STARLING_X86_VECTOR_MATH
    __builtin_cpu_init();
    switch (width) {
        case Width::scalar:
        case Width::sse2:
            return true;
        // GCC's checks include the operating system's support for the wider registers.
        case Width::avx:
            return __builtin_cpu_supports("avx");
        case Width::avx512:
            return __builtin_cpu_supports("avx512f");
    }
    return false;
#else
    return width == Width::scalar;
#endif
}

Kernels kernels(Width width) {
    switch (width) {
#if STARLING_X86_VECTOR_MATH
        case Width::sse2:
            return {sincos_sse2, atan2_sse2, log_sse2, pow_sse2};
        case Width::avx:
            return {detail::sincos_avx, detail::atan2_avx, detail::log_avx, detail::pow_avx};
        case Width::avx512:
            return {detail::sincos_avx512, detail::atan2_avx512, detail::log_avx512,
                    detail::pow_avx512};
#else
        case Width::sse2:
        case Width::avx:
        case Width::avx512:
            break;
#endif
        case Width::scalar:
            break;
    }
    return {sincos_scalar, atan2_scalar, log_scalar, pow_scalar};
}

Width widest() {
    for (Width w : {Width::avx512, Width::avx, Width::sse2})
        if (runs(w)) return w;
    return Width::scalar;
}

// The widest unit, or the one STARLING_VECTOR_WIDTH names (scalar, sse2, avx, avx512): the
// results are the same, so this only changes the speed; tests use it to run a whole experiment
// the way a machine with narrower vector units would (docs/performance.md).
Width chosen_width() {
    const char* wanted = std::getenv("STARLING_VECTOR_WIDTH");
    if (wanted == nullptr || *wanted == '\0') return widest();
    for (Width w : {Width::scalar, Width::sse2, Width::avx, Width::avx512})
        if (name(w) == wanted) {
            if (runs(w)) return w;
            std::fprintf(stderr,
                         "starling: STARLING_VECTOR_WIDTH=%s: this processor has no such "
                         "unit; using %s\n",
                         wanted, std::string(name(widest())).c_str());
            return widest();
        }
    std::fprintf(stderr,
                 "starling: STARLING_VECTOR_WIDTH=%s is none of scalar, sse2, avx, avx512; "
                 "using %s\n",
                 wanted, std::string(name(widest())).c_str());
    return widest();
}

// Chosen once; every call after the first is a load and an indirect call.
const Kernels& selected_kernels() {
    static const Kernels chosen = kernels(selected_width());
    return chosen;
}

Kernels checked_kernels(Width width) {
    if (!runs(width))
        throw Error(
            fmt::format("vector_math: this processor or build has no {} unit", name(width)));
    return kernels(width);
}

void check_sizes(std::string_view what, std::size_t in, std::size_t in2, std::size_t out,
                 std::size_t out2) {
    if (in2 != in || out != in || out2 != in)
        throw Error(fmt::format("vector_math::{}: arrays of different sizes ({}, {}, {}, {})", what,
                                in, in2, out, out2));
}

}  // namespace

void sincos(std::span<const double> angles, std::span<double> sines, std::span<double> cosines) {
    check_sizes("sincos", angles.size(), angles.size(), sines.size(), cosines.size());
    selected_kernels().sincos(angles.data(), sines.data(), cosines.data(), angles.size());
}

void sincos(Width width, std::span<const double> angles, std::span<double> sines,
            std::span<double> cosines) {
    check_sizes("sincos", angles.size(), angles.size(), sines.size(), cosines.size());
    checked_kernels(width).sincos(angles.data(), sines.data(), cosines.data(), angles.size());
}

void atan2(std::span<const double> y, std::span<const double> x, std::span<double> angles) {
    check_sizes("atan2", y.size(), x.size(), angles.size(), angles.size());
    selected_kernels().atan2(y.data(), x.data(), angles.data(), y.size());
}

void atan2(Width width, std::span<const double> y, std::span<const double> x,
           std::span<double> angles) {
    check_sizes("atan2", y.size(), x.size(), angles.size(), angles.size());
    checked_kernels(width).atan2(y.data(), x.data(), angles.data(), y.size());
}

void log(std::span<const double> x, std::span<double> out) {
    check_sizes("log", x.size(), x.size(), out.size(), out.size());
    selected_kernels().log(x.data(), out.data(), x.size());
}

void log(Width width, std::span<const double> x, std::span<double> out) {
    check_sizes("log", x.size(), x.size(), out.size(), out.size());
    checked_kernels(width).log(x.data(), out.data(), x.size());
}

void pow(std::span<const double> x, std::span<const double> y, std::span<double> out) {
    check_sizes("pow", x.size(), y.size(), out.size(), out.size());
    selected_kernels().pow(x.data(), y.data(), out.data(), x.size());
}

void pow(Width width, std::span<const double> x, std::span<const double> y, std::span<double> out) {
    check_sizes("pow", x.size(), y.size(), out.size(), out.size());
    checked_kernels(width).pow(x.data(), y.data(), out.data(), x.size());
}

// One value at a time. On x86-64 the value goes through SSE2's two-lane function (both lanes the
// same argument), which SSE2 guarantees on every x86-64 and which gives the portable function's
// bits (SLEEF's deterministic functions compute every lane of every width alike); it is about a
// third cheaper than the portable function (a pow: 62 against 90 ns here). Elsewhere, the
// portable function. tests/framework/vector_math_test.cpp compares the two.
#if STARLING_X86_VECTOR_MATH
#define STARLING_ONE_VALUE(function, ...) \
    _mm_cvtsd_f64(Sleef_cinz_##function##d2_u10sse2(__VA_ARGS__))
#define STARLING_LANES(x) _mm_set1_pd(x)
#else
#define STARLING_ONE_VALUE(function, ...) Sleef_cinz_##function##d1_u10purec(__VA_ARGS__)
#define STARLING_LANES(x) (x)
#endif

double atan2(double y, double x) {
    return STARLING_ONE_VALUE(atan2, STARLING_LANES(y), STARLING_LANES(x));
}
double asin(double x) {
    return STARLING_ONE_VALUE(asin, STARLING_LANES(x));
}
double sin(double x) {
    return STARLING_ONE_VALUE(sin, STARLING_LANES(x));
}
double cos(double x) {
    return STARLING_ONE_VALUE(cos, STARLING_LANES(x));
}
double tan(double x) {
    return STARLING_ONE_VALUE(tan, STARLING_LANES(x));
}
double exp(double x) {
    return STARLING_ONE_VALUE(exp, STARLING_LANES(x));
}
double log(double x) {
    return STARLING_ONE_VALUE(log, STARLING_LANES(x));
}
double log1p(double x) {
    return STARLING_ONE_VALUE(log1p, STARLING_LANES(x));
}
double pow(double x, double y) {
    return STARLING_ONE_VALUE(pow, STARLING_LANES(x), STARLING_LANES(y));
}

#undef STARLING_ONE_VALUE
#undef STARLING_LANES

std::vector<Width> available_widths() {
    std::vector<Width> widths;
    for (Width w : {Width::scalar, Width::sse2, Width::avx, Width::avx512})
        if (runs(w)) widths.push_back(w);
    return widths;
}

Width selected_width() {
    static const Width chosen = chosen_width();
    return chosen;
}

std::string_view name(Width width) {
    switch (width) {
        case Width::scalar:
            return "scalar";
        case Width::sse2:
            return "sse2";
        case Width::avx:
            return "avx";
        case Width::avx512:
            return "avx512";
    }
    return "unknown";
}

}  // namespace starling::vector_math
