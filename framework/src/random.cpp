#include "starling/random.hpp"

#include <cmath>
#include <numbers>

namespace starling {

std::uint64_t Random::below(std::uint64_t n) {
    // Rejection from the largest multiple of n: exact and portable.
    const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
    std::uint64_t v;
    do {
        v = engine_();
    } while (v >= limit);
    return v % n;
}

double Random::normal() {
    const double u1 = uniform_open_zero();
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double Random::cauchy(double location, double scale) {
    return location + scale * std::tan(std::numbers::pi * (uniform() - 0.5));
}

std::uint64_t fnv1a64(std::string_view text) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char c : text) {
        h ^= c;
        h *= 0x100000001b3ULL;
    }
    return h;
}

std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
}

std::uint64_t derive_seed(std::uint64_t base_seed, std::string_view problem,
                          std::string_view algorithm, std::uint64_t run_index) {
    std::uint64_t s = splitmix64(base_seed ^ 0x9E3779B97F4A7C15ULL);
    s = splitmix64(s ^ fnv1a64(problem));
    s = splitmix64(s ^ fnv1a64(algorithm));
    return splitmix64(s ^ run_index);
}

}  // namespace starling
