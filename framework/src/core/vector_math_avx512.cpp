// The AVX-512 kernels of vector_math.cpp, compiled with -mavx512f; the same rules as
// vector_math_avx.cpp. SLEEF's "nofma" builds of them: fused multiply-adds would round
// differently from the narrower widths.
#include "vector_math_lanes.hpp"

#include <sleef.h>

namespace starling::vector_math::detail {

void sincos_avx512(const double* angles, double* sines, double* cosines, std::size_t count) {
    in_lanes<8>(angles, sines, cosines, count, [](const double* a, double* s, double* c) {
        const Sleef___m512d_2 r = Sleef_cinz_sincosd8_u10avx512fnofma(_mm512_loadu_pd(a));
        _mm512_storeu_pd(s, r.x);
        _mm512_storeu_pd(c, r.y);
    });
}

void atan2_avx512(const double* y, const double* x, double* out, std::size_t count) {
    in_lanes_binary<8>(y, x, out, count, [](const double* a, const double* b, double* c) {
        _mm512_storeu_pd(
            c, Sleef_cinz_atan2d8_u10avx512fnofma(_mm512_loadu_pd(a), _mm512_loadu_pd(b)));
    });
}

void log_avx512(const double* x, double* out, std::size_t count) {
    in_lanes_unary<8>(x, out, count, [](const double* a, double* b) {
        _mm512_storeu_pd(b, Sleef_cinz_logd8_u10avx512fnofma(_mm512_loadu_pd(a)));
    });
}

void pow_avx512(const double* x, const double* y, double* out, std::size_t count) {
    in_lanes_binary<8>(x, y, out, count, [](const double* a, const double* b, double* c) {
        _mm512_storeu_pd(c,
                         Sleef_cinz_powd8_u10avx512fnofma(_mm512_loadu_pd(a), _mm512_loadu_pd(b)));
    });
}

}  // namespace starling::vector_math::detail
