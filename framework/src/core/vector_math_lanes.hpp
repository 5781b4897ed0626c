#pragma once
// The loops of every vector width of vector_math.cpp: apply a kernel of Lanes values at a time
// and pad the last partial vector (each lane is computed on its own, so padding changes no
// result). Each width's file instantiates them with its own lambdas, whose types are local to
// that file: no copy compiled for a wider instruction set can be shared with another file.

#include <cstddef>

namespace starling::vector_math::detail {

// One input, two outputs (sincos).
template <std::size_t Lanes, class OneVector>
inline void in_lanes(const double* in, double* out1, double* out2, std::size_t count,
                     OneVector one_vector) {
    std::size_t i = 0;
    for (; i + Lanes <= count; i += Lanes)
        one_vector(in + i, out1 + i, out2 + i);
    if (i == count) return;
    double a[Lanes] = {}, b[Lanes], c[Lanes];
    for (std::size_t j = 0; i + j < count; ++j)
        a[j] = in[i + j];
    one_vector(a, b, c);
    for (std::size_t j = 0; i + j < count; ++j) {
        out1[i + j] = b[j];
        out2[i + j] = c[j];
    }
}

// One input, one output (log). The padding is 1: log(1) raises no exception.
template <std::size_t Lanes, class OneVector>
inline void in_lanes_unary(const double* in, double* out, std::size_t count, OneVector one_vector) {
    std::size_t i = 0;
    for (; i + Lanes <= count; i += Lanes)
        one_vector(in + i, out + i);
    if (i == count) return;
    double a[Lanes], b[Lanes];
    for (std::size_t j = 0; j < Lanes; ++j)
        a[j] = i + j < count ? in[i + j] : 1.0;
    one_vector(a, b);
    for (std::size_t j = 0; i + j < count; ++j)
        out[i + j] = b[j];
}

// Two inputs, one output (atan2, pow). The padding is 1: atan2(1, 1) and pow(1, 1) raise no
// exception.
template <std::size_t Lanes, class OneVector>
inline void in_lanes_binary(const double* in1, const double* in2, double* out, std::size_t count,
                            OneVector one_vector) {
    std::size_t i = 0;
    for (; i + Lanes <= count; i += Lanes)
        one_vector(in1 + i, in2 + i, out + i);
    if (i == count) return;
    double a[Lanes], b[Lanes], c[Lanes];
    for (std::size_t j = 0; j < Lanes; ++j) {
        a[j] = i + j < count ? in1[i + j] : 1.0;
        b[j] = i + j < count ? in2[i + j] : 1.0;
    }
    one_vector(a, b, c);
    for (std::size_t j = 0; i + j < count; ++j)
        out[i + j] = c[j];
}

}  // namespace starling::vector_math::detail
