#include "starling/core/random.hpp"
#include "starling/core/vector_math.hpp"
#include "starling/core/vector_versions.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>

namespace starling {

namespace {
// MT19937-64's parameters ([rand.predef]).
constexpr std::size_t shift_m = 156;
constexpr std::uint64_t matrix_a = 0xB5026F5AA96619E9ULL;
constexpr std::uint64_t upper_mask = 0xFFFFFFFF80000000ULL;  // the high 33 bits
constexpr std::uint64_t lower_mask = 0x7FFFFFFFULL;
constexpr std::uint64_t init_multiplier = 6364136223846793005ULL;

// The block loops are integer shifts, masks and exact conversions: they are compiled for
// several instruction sets, each giving the same bits (vector_versions.hpp).
inline std::uint64_t twist(std::uint64_t current, std::uint64_t next, std::uint64_t far) {
    const std::uint64_t y = (current & upper_mask) | (next & lower_mask);
    return far ^ (y >> 1) ^ ((0 - (y & 1)) & matrix_a);
}
}  // namespace

Mt19937_64::Mt19937_64(std::uint64_t seed) {
    state_[0] = seed;
    for (std::size_t i = 1; i < state_size; ++i)
        state_[i] = init_multiplier * (state_[i - 1] ^ (state_[i - 1] >> 62)) + i;
}

STARLING_INTEGER_CLONES void Mt19937_64::refill() {
    constexpr std::size_t n = state_size, m = shift_m;
    std::uint64_t* x = state_.data();
    // Three loops with no dependence inside each, so each vectorises: [0, n - m) reads the old
    // words at i + m; [n - m, n - 1) the new ones at i + m - n; the last wraps to word 0.
    for (std::size_t i = 0; i < n - m; ++i)
        x[i] = twist(x[i], x[i + 1], x[i + m]);
    for (std::size_t i = n - m; i < n - 1; ++i)
        x[i] = twist(x[i], x[i + 1], x[i + m - n]);
    x[n - 1] = twist(x[n - 1], x[0], x[m - 1]);
    for (std::size_t i = 0; i < n; ++i) {
        std::uint64_t z = x[i];
        z ^= (z >> 29) & 0x5555555555555555ULL;
        z ^= (z << 17) & 0x71D67FFFEDA60000ULL;
        z ^= (z << 37) & 0xFFF7EEE000000000ULL;
        z ^= z >> 43;
        output_[i] = z;
    }
    next_ = 0;
}

std::span<const std::uint64_t> Mt19937_64::take(std::size_t n) {
    if (next_ == state_size) refill();
    const std::size_t count = std::min(n, state_size - next_);
    const std::span<const std::uint64_t> words(output_.data() + next_, count);
    next_ += count;
    return words;
}

void Mt19937_64::generate(std::span<std::uint64_t> out) {
    for (std::size_t done = 0; done < out.size();) {
        const auto words = take(out.size() - done);
        std::copy(words.begin(), words.end(), out.data() + done);
        done += words.size();
    }
}

namespace {
// Random::to_unit over a block: double(word >> 11) * 2^-53, bit for bit. x86-64 has no vector
// conversion from 64-bit integers before AVX-512, so the 53-bit integer is split into its high
// 21 and low 32 bits, each written into the mantissa of a double with a fixed exponent (2^84
// and 2^52) and the exponent's value subtracted: both steps are exact, and so is the sum, the
// integer itself (below 2^53); the scaling by 2^-53 is exact too. The loop vectorises.
STARLING_INTEGER_CLONES void to_unit_block(const std::uint64_t* words, double* out, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t bits53 = words[i] >> 11;
        const double high = std::bit_cast<double>((bits53 >> 32) | 0x4530000000000000ULL) - 0x1p84;
        const double low =
            std::bit_cast<double>((bits53 & 0xFFFFFFFFULL) | 0x4330000000000000ULL) - 0x1p52;
        out[i] = (high + low) * 0x1.0p-53;
    }
}
}  // namespace

void Random::to_unit(std::span<const std::uint64_t> words, std::span<double> out) {
    to_unit_block(words.data(), out.data(), std::min(words.size(), out.size()));
}

void Random::uniform(std::span<double> out) {
    // Converted straight from the engine's block of outputs, in a loop that vectorises.
    for (std::size_t done = 0; done < out.size();) {
        const auto words = engine_.take(out.size() - done);
        to_unit_block(words.data(), out.data() + done, words.size());
        done += words.size();
    }
}

std::uint64_t Random::below(std::uint64_t n) {
    // Rejection from the largest multiple of n: exact and portable.
    if (n != below_n_) {
        below_n_ = n;
        below_limit_ = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
    }
    const std::uint64_t limit = below_limit_;
    std::uint64_t v;
    do {
        v = engine_();
    } while (v >= limit);
    return v % n;
}

double Random::normal() {
    const double u1 = uniform_open_zero();
    const double u2 = uniform();
    return std::sqrt(-2.0 * vector_math::log(u1)) * vector_math::cos(2.0 * std::numbers::pi * u2);
}

double Random::cauchy(double location, double scale) {
    return location + scale * vector_math::tan(std::numbers::pi * (uniform() - 0.5));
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
