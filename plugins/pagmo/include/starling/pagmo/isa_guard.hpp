#pragma once
// Include this before any pagmo header.
//
// Debian's libpagmo is compiled for the baseline instruction set of its architecture (on x86-64:
// SSE2, no AVX), and Eigen picks its heap alignment from the instruction set of each translation
// unit (EIGEN_MAX_ALIGN_BYTES: 16 for SSE2, 32 with AVX, 64 with AVX-512). pagmo's cmaes and xnes
// hold Eigen matrices that are allocated on one side of the library boundary and freed on the
// other; if our side is compiled with -march=native the two disagree and cmaes crashes when it is
// destroyed. This check turns that crash into a compile error. The fix is to pin the alignment to
// the library's with -DEIGEN_MAX_ALIGN_BYTES=16 (the `native` preset does), or to drop
// -march=native (or -mavx...) from the flags of the code that includes pagmo (see
// plugins/pagmo/CMakeLists.txt).

#include <Eigen/Core>

#if defined(__x86_64__) || defined(_M_X64)
static_assert(EIGEN_MAX_ALIGN_BYTES == 16,
              "starling's pagmo bridge must use Debian's libpagmo's Eigen alignment (16 bytes): "
              "with -march=native or -mavx add -DEIGEN_MAX_ALIGN_BYTES=16, or pagmo's cmaes "
              "would crash on destruction");
#endif
