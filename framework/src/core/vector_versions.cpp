#include "starling/core/vector_versions.hpp"

#include "starling/core/vector_math.hpp"

namespace starling::vector_versions {

Version selected_version() {
#if STARLING_HAS_VECTOR_VERSIONS
    static const Version chosen = [] {
        // vector_math chooses only a width the processor runs (AVX-512F implies AVX2); AVX
        // alone does not have AVX2. GCC's check includes the operating system's support.
        const vector_math::Width width = vector_math::selected_width();
        if (width == vector_math::Width::avx512) return Version::avx512;
        __builtin_cpu_init();
        if (width == vector_math::Width::avx && __builtin_cpu_supports("avx2"))
            return Version::avx2;
        return Version::baseline;
    }();
    return chosen;
#else
    return Version::baseline;
#endif
}

std::string_view name(Version version) {
    switch (version) {
        case Version::baseline:
            return "baseline";
        case Version::avx2:
            return "avx2";
        case Version::avx512:
            return "avx512";
    }
    return "unknown";
}

}  // namespace starling::vector_versions
