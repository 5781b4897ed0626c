#pragma once
// Loops compiled for several instruction sets, so that the default build uses AVX2 or AVX-512
// where the processor has them, without -march=native.
//
// Every version computes each lane with the baseline's operations (+ - * /, sqrt, comparisons)
// in the same order, so every version gives the same bits. That relies on the project's
// -ffp-contract=off (CMakeLists.txt): GCC would otherwise fuse a * b + c into one multiply-add,
// which rounds once instead of twice, in the AVX-512 version (GCC 12's target("avx512f")
// enables FMA) and not in the others. tests/framework/check_no_fused_multiply_add.sh checks the
// machine code for them.
//
// Two ways, for two kinds of loop:
// - STARLING_VECTOR_FUNCTION(name, body, (parameters), (arguments)), for floating-point loops:
//   defines `void name(parameters)`, which calls an AVX-512, an AVX2 or a baseline copy of
//   `body` (an always-inline function), chosen once by the vector width vector_math uses
//   (vector_math::selected_width()). So STARLING_VECTOR_WIDTH=sse2 picks the baseline copy, and
//   tests/path_planning/other_machine_test.cpp compares its results with this machine's.
// - STARLING_INTEGER_CLONES, for integer-only loops (shifts, masks, exact conversions), which
//   any instruction set computes alike: GCC's target_clones, the dynamic loader picks the copy;
//   x86-64-v4 is allowed there.
//
// Elsewhere (Clang, whose version 14 refuses clones of a member declared without them; the
// sanitizer build; other processors) there is one copy, for the baseline.

#include <string_view>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__ELF__) && \
    !defined(__SANITIZE_ADDRESS__)
#define STARLING_HAS_VECTOR_VERSIONS 1
#define STARLING_INTEGER_CLONES __attribute__((target_clones("arch=x86-64-v4", "avx2", "default")))
#else
#define STARLING_HAS_VECTOR_VERSIONS 0
#define STARLING_INTEGER_CLONES
#endif

namespace starling::vector_versions {

enum class Version { baseline, avx2, avx512 };

// AVX-512 where vector_math uses 8 lanes, AVX2 where it uses 4 and the processor has AVX2, the
// baseline otherwise (and always in a build without versions).
Version selected_version();
std::string_view name(Version version);

template <class Function>
Function pick(Function avx512, Function avx2, Function baseline) {
    switch (selected_version()) {
        case Version::avx512:
            return avx512;
        case Version::avx2:
            return avx2;
        case Version::baseline:
            break;
    }
    return baseline;
}

}  // namespace starling::vector_versions

#if STARLING_HAS_VECTOR_VERSIONS
#define STARLING_VECTOR_FUNCTION(name, body, parameters, arguments)                         \
    [[gnu::target("avx512f")]] void name##_avx512 parameters {                              \
        body arguments;                                                                     \
    }                                                                                       \
    [[gnu::target("avx2")]] void name##_avx2 parameters {                                   \
        body arguments;                                                                     \
    }                                                                                       \
    void name##_baseline parameters {                                                       \
        body arguments;                                                                     \
    }                                                                                       \
    void name parameters {                                                                  \
        static const auto chosen =                                                          \
            ::starling::vector_versions::pick(name##_avx512, name##_avx2, name##_baseline); \
        chosen arguments;                                                                   \
    }
#else
#define STARLING_VECTOR_FUNCTION(name, body, parameters, arguments) \
    void name parameters {                                          \
        body arguments;                                             \
    }
#endif
