#pragma once
// Elementary functions over arrays of doubles, on the machine's vector units, with the same bits
// on every machine.
//
// The functions come from SLEEF (Debian's libsleef), from its deterministic functions
// (the "cinz" ones: no fused multiply-add, so every vector width computes each lane with the
// same operations in the same order). Whichever width the machine has, 2 lanes (SSE2, every
// x86-64), 4 (AVX) or 8 (AVX-512), or one at a time (other processors), a given argument gets
// the same result, bit for bit; the error is at most 1 ulp (SLEEF's u10 accuracy). glibc's own
// sin, cos and atan2 are not like that: they pick variants by processor (with and without fused
// multiply-adds) that differ in the last bit. The width is chosen once, at the first call, from
// what the processor reports, or from the environment variable STARLING_VECTOR_WIDTH.
//
// A spherical-chain decode computes two sines and cosines per waypoint: done one call at a
// time through glibc, they were a quarter of an SPSO run (docs/performance.md).

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace starling::vector_math {

// sines[i] = sin(angles[i]), cosines[i] = cos(angles[i]). The three spans have the same size.
// Nothing is allocated.
void sincos(std::span<const double> angles, std::span<double> sines, std::span<double> cosines);
// angles[i] = atan2(y[i], x[i]), in radians. The three spans have the same size.
void atan2(std::span<const double> y, std::span<const double> x, std::span<double> angles);
// out[i] = log(x[i]), the natural logarithm. The two spans have the same size.
void log(std::span<const double> x, std::span<double> out);
// out[i] = pow(x[i], y[i]). The three spans have the same size.
void pow(std::span<const double> x, std::span<const double> y, std::span<double> out);
// One value at a time: the values of SLEEF's portable functions (the arrays' atan2, log and pow
// give the same bits as these), within 1 ulp, the same bits on every processor; on x86-64 they
// are computed in an SSE2 lane, which is cheaper. Everything whose result feeds a run (the
// random draws, the optimizers' updates, the constraint rules, the encodings) uses these rather
// than <cmath>'s, whose glibc variants differ between processors with and without FMA.
double atan2(double y, double x);
double asin(double x);
double sin(double x);
double cos(double x);
double tan(double x);
double exp(double x);
double log(double x);
double log1p(double x);
double pow(double x, double y);

// The vector widths this build can use, and the one the array functions use; for tests and
// `starling
// --version`. Every width gives the same bits (tests/framework/vector_math_test.cpp).
enum class Width { scalar = 1, sse2 = 2, avx = 4, avx512 = 8 };
std::vector<Width> available_widths();  // the ones this processor runs, narrowest first
Width selected_width();                 // the widest, unless STARLING_VECTOR_WIDTH names another
std::string_view name(Width width);
// The same at a given width; throw starling::Error when this processor does not run it.
void sincos(Width width, std::span<const double> angles, std::span<double> sines,
            std::span<double> cosines);
void atan2(Width width, std::span<const double> y, std::span<const double> x,
           std::span<double> angles);
void log(Width width, std::span<const double> x, std::span<double> out);
void pow(Width width, std::span<const double> x, std::span<const double> y, std::span<double> out);

}  // namespace starling::vector_math
