#pragma once
// Include this before any pagmo header.
//
// Debian's libpagmo is compiled for the baseline instruction set of its architecture (on x86-64:
// SSE2, no AVX), where Eigen takes its heap blocks straight from malloc (16 bytes aligned) and
// returns them with free. Eigen picks its alignment from the instruction set of each translation
// unit: with AVX (-march=native, -mavx) it wants 32 bytes and aligns by hand, an offset into a
// larger malloc block with the real pointer stored before it. pagmo's cmaes and xnes hold Eigen
// matrices that are allocated on one side of the library boundary and freed on the other, so the
// two schemes meet and cmaes crashes when it is destroyed. This check turns that crash into a
// compile error. The fix is to pin Eigen to malloc's alignment with
// -DEIGEN_MAX_ALIGN_BYTES=16 -DEIGEN_MALLOC_ALREADY_ALIGNED=1 (the `native` preset does), or to
// drop -march=native (or -mavx...) from the flags of the code that includes pagmo (see
// plugins/pagmo/CMakeLists.txt).

#include <Eigen/Core>

#if defined(__x86_64__) || defined(_M_X64)
static_assert(EIGEN_MAX_ALIGN_BYTES == 16 && EIGEN_MALLOC_ALREADY_ALIGNED,
              "starling's pagmo bridge must allocate Eigen's blocks as Debian's libpagmo does "
              "(plain malloc, 16 bytes): with -march=native or -mavx add "
              "-DEIGEN_MAX_ALIGN_BYTES=16 -DEIGEN_MALLOC_ALREADY_ALIGNED=1, or pagmo's cmaes "
              "would crash on destruction");
#endif
