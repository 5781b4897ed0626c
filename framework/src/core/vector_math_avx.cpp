// The AVX kernels of vector_math.cpp. This file alone is compiled with -mavx (framework/
// CMakeLists.txt), and it defines nothing inline that other files share: otherwise the linker
// could keep this file's AVX copy of a common inline function for the whole library, and a
// machine without AVX would crash. Only called where the processor reports AVX.
#include "vector_math_lanes.hpp"

#include <sleef.h>

namespace starling::vector_math::detail {

void sincos_avx(const double* angles, double* sines, double* cosines, std::size_t count) {
    in_lanes<4>(angles, sines, cosines, count, [](const double* a, double* s, double* c) {
        const Sleef___m256d_2 r = Sleef_cinz_sincosd4_u10avx(_mm256_loadu_pd(a));
        _mm256_storeu_pd(s, r.x);
        _mm256_storeu_pd(c, r.y);
    });
}

void atan2_avx(const double* y, const double* x, double* out, std::size_t count) {
    in_lanes_binary<4>(y, x, out, count, [](const double* a, const double* b, double* c) {
        _mm256_storeu_pd(c, Sleef_cinz_atan2d4_u10avx(_mm256_loadu_pd(a), _mm256_loadu_pd(b)));
    });
}

void log_avx(const double* x, double* out, std::size_t count) {
    in_lanes_unary<4>(x, out, count, [](const double* a, double* b) {
        _mm256_storeu_pd(b, Sleef_cinz_logd4_u10avx(_mm256_loadu_pd(a)));
    });
}

void pow_avx(const double* x, const double* y, double* out, std::size_t count) {
    in_lanes_binary<4>(x, y, out, count, [](const double* a, const double* b, double* c) {
        _mm256_storeu_pd(c, Sleef_cinz_powd4_u10avx(_mm256_loadu_pd(a), _mm256_loadu_pd(b)));
    });
}

}  // namespace starling::vector_math::detail
