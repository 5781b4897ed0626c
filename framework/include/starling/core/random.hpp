#pragma once
// The one random source of a run. Every optimizer takes its randomness from the Random it is
// given and never makes its own, so a run is a pure function of its seed.
//
// The engine is MT19937-64, the generator std::mt19937_64 is (its output sequence is fixed by
// the C++ standard, [rand.predef]; tests compare the two word for word). It is written here so
// that a whole block of 312 outputs is twisted and tempered at once in loops the compiler
// vectorises, and a draw is a load from that block: the same numbers as std::mt19937_64 at a
// fraction of the cost (an SPSO run draws two per coordinate and particle). The distributions
// are written here too (not std::uniform_real_distribution and friends, whose algorithms differ
// between standard libraries), so the same seed gives the same numbers on every platform and
// compiler.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace starling {

// MT19937-64 (Matsumoto & Nishimura 2000; std::mt19937_64 seeded with one integer).
class Mt19937_64 {
  public:
    static constexpr std::size_t state_size = 312;

    explicit Mt19937_64(std::uint64_t seed);
    std::uint64_t operator()() {
        if (next_ == state_size) refill();
        return output_[next_++];
    }
    // The next out.size() outputs, in order: the same as calling operator() that often.
    void generate(std::span<std::uint64_t> out);
    // The next outputs, at most n and at least one, read in place from the current block (no
    // copy): the same as calling operator() that often.
    std::span<const std::uint64_t> take(std::size_t n);

  private:
    void refill();  // twists the state and tempers the whole block into output_

    std::array<std::uint64_t, state_size> state_;
    std::array<std::uint64_t, state_size> output_;
    std::size_t next_ = state_size;
};

class Random {
  public:
    explicit Random(std::uint64_t seed) : engine_(seed) {}

    std::uint64_t next_u64() { return engine_(); }
    // Uniform in [0, 1), 53 random bits.
    double uniform() { return to_unit(engine_()); }
    // out.size() values of uniform(), in order: the same numbers as that many calls.
    void uniform(std::span<double> out);
    // Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    // Uniform in (0, 1]: safe to take the logarithm of.
    double uniform_open_zero() { return 1.0 - uniform(); }
    // Uniform integer in [0, n), unbiased (rejection). n must be positive.
    std::uint64_t below(std::uint64_t n);
    // Standard normal (Box-Muller, one value per call: no hidden cached state).
    double normal();
    double normal(double mean, double sigma) { return mean + sigma * normal(); }
    // Cauchy(location, scale).
    double cauchy(double location, double scale);
    bool bernoulli(double p) { return uniform() < p; }

    // The 53 high bits of a 64-bit word as a double in [0, 1).
    static double to_unit(std::uint64_t word) {
        return static_cast<double>(word >> 11) * 0x1.0p-53;
    }
    // to_unit of each word (out.size() == words.size()), the same bits, on the vector units.
    static void to_unit(std::span<const std::uint64_t> words, std::span<double> out);

  private:
    Mt19937_64 engine_;
    // below()'s rejection limit for the last n asked for: optimizers ask for the same n again and
    // again (a population's size), and the limit costs a 64-bit division.
    std::uint64_t below_n_ = 0;
    std::uint64_t below_limit_ = 0;
};

// 64-bit FNV-1a of a string: a stable, platform-independent hash for names.
std::uint64_t fnv1a64(std::string_view text);
// SplitMix64's finaliser: a bijective mix of 64 bits.
std::uint64_t splitmix64(std::uint64_t x);

// The seed of one run, from the experiment's base seed, the problem's and the algorithm's
// identifiers and the run index:
//   s = splitmix64(base ^ 0x9E3779B97F4A7C15)
//   s = splitmix64(s ^ fnv1a64(problem))
//   s = splitmix64(s ^ fnv1a64(algorithm))
//   s = splitmix64(s ^ run_index)
// Any single run can be re-run alone from these four values.
std::uint64_t derive_seed(std::uint64_t base_seed, std::string_view problem,
                          std::string_view algorithm, std::uint64_t run_index);

}  // namespace starling
