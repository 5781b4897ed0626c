#pragma once
// GCC function multi-versioning for the loops the compiler vectorises: a function marked with
// one of these is compiled once per instruction set, and the dynamic loader picks the widest
// the processor runs (an ifunc), so the default build uses AVX2 or AVX-512 without
// -march=native.
//
// Each lane computes what the scalar code computes, so every version gives the same bits:
// - STARLING_INTEGER_CLONES is for integer-only loops (shifts, masks, exact conversions), which
//   any instruction set computes alike; x86-64-v4 is allowed there.
// - STARLING_FLOATING_CLONES is for floating-point loops. It relies on the project's
//   -ffp-contract=off (CMakeLists.txt): GCC would otherwise fuse a * b + c into one
//   multiply-add, which rounds once instead of twice, in the AVX-512 version (GCC 12's
//   target("avx512f") enables FMA) and not in the others.
//
// Elsewhere (Clang, whose version 14 refuses clones of a member declared without them; the
// sanitizer build; non-x86) the functions are compiled once, for the baseline.

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__ELF__) && \
    !defined(__SANITIZE_ADDRESS__)
#define STARLING_INTEGER_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#define STARLING_FLOATING_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define STARLING_INTEGER_CLONES
#define STARLING_FLOATING_CLONES
#endif
