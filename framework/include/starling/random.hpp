#pragma once
// The one random source of a run. Every optimizer takes its randomness from the Random it is
// given and never makes its own, so a run is a pure function of its seed.
//
// The engine is std::mt19937_64, whose output sequence the C++ standard fixes; the
// distributions are written here (not std::uniform_real_distribution and friends, whose
// algorithms differ between standard libraries), so the same seed gives the same numbers on
// every platform and compiler.

#include <cstdint>
#include <random>
#include <string_view>

namespace starling {

class Random {
  public:
    explicit Random(std::uint64_t seed) : engine_(seed) {}

    std::uint64_t next_u64() { return engine_(); }
    // Uniform in [0, 1), 53 random bits.
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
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

  private:
    std::mt19937_64 engine_;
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
