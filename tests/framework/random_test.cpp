#include "starling/core/random.hpp"

#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <random>
#include <vector>

using namespace starling;

TEST_CASE("mt19937_64 stream is the standard's", "[random]") {
    // The C++ standard fixes the 10000th output of a default-seeded mt19937_64
    // ([rand.predef]): 9981545732273789042. Our Random(5489) is that engine.
    Random r(5489);
    std::uint64_t v = 0;
    for (int i = 0; i < 10000; ++i)
        v = r.next_u64();
    CHECK(v == 9981545732273789042ULL);
}

TEST_CASE("Mt19937_64 gives std::mt19937_64's words, one at a time and in blocks", "[random]") {
    // Seeds of every kind (0, small, the standard's default, the top bit set) and enough words
    // to cross many twists of the 312-word state; blocks of odd sizes straddle the twists.
    for (const std::uint64_t seed : {0ULL, 1ULL, 5489ULL, 2021ULL, 0x9E3779B97F4A7C15ULL, ~0ULL}) {
        std::mt19937_64 standard(seed);
        Mt19937_64 ours(seed), blocks(seed);
        std::vector<std::uint64_t> block;
        std::size_t mismatches = 0;
        for (std::size_t size : {1u, 311u, 312u, 313u, 7u, 1000u, 2500u, 3u}) {
            block.resize(size);
            blocks.generate(block);
            for (std::size_t k = 0; k < size; ++k) {
                const std::uint64_t word = standard();
                mismatches += ours() != word;
                mismatches += block[k] != word;
            }
        }
        INFO("seed " << seed);
        CHECK(mismatches == 0);
    }
}

TEST_CASE("uniform(span) draws the same numbers as uniform() called that often", "[random]") {
    Random one(77), bulk(77);
    std::vector<double> block;
    for (std::size_t size : {0u, 1u, 60u, 311u, 700u, 5u}) {
        block.assign(size, -1.0);
        bulk.uniform(block);
        for (const double u : block)
            REQUIRE(u == one.uniform());
    }
    // Interleaving stays in step.
    CHECK(one.next_u64() == bulk.next_u64());
    CHECK(one.normal() == bulk.normal());
}

TEST_CASE("to_unit over a block gives the one-word conversion's bits, edge words included",
          "[random]") {
    // The block conversion builds the double from the word's bits (no integer conversion
    // instruction): the words where that could go wrong are the extremes of the 53 bits kept,
    // of their high 21 and low 32, and the 11 bits dropped.
    std::vector<std::uint64_t> words = {0ULL,
                                        ~0ULL,
                                        1ULL << 11,
                                        (1ULL << 11) - 1,
                                        1ULL << 63,
                                        (1ULL << 63) - 1,
                                        0xFFFFFFFFULL << 11,
                                        0x100000000ULL << 11,
                                        0x1FFFFFULL << 43,
                                        0xFFFFFFFFFFFFF800ULL,
                                        0x8000000000000800ULL};
    Mt19937_64 engine(9);
    for (int k = 0; k < 4000; ++k)
        words.push_back(engine());
    for (std::size_t tail = 0; tail < 9; ++tail) {  // every remainder of the vector widths
        const std::span<const std::uint64_t> some(words.data(), words.size() - tail);
        std::vector<double> out(some.size(), -1.0);
        Random::to_unit(some, out);
        std::size_t mismatches = 0;
        for (std::size_t i = 0; i < some.size(); ++i)
            mismatches += std::bit_cast<std::uint64_t>(out[i]) !=
                          std::bit_cast<std::uint64_t>(Random::to_unit(some[i]));
        INFO("block of " << some.size());
        CHECK(mismatches == 0);
    }
    std::vector<double> edges(3);
    Random::to_unit(std::vector<std::uint64_t>{0ULL, ~0ULL, 1ULL << 63}, edges);
    CHECK(edges[0] == 0.0);
    CHECK(edges[1] == 1.0 - 0x1p-53);
    CHECK(edges[2] == 0.5);
}

TEST_CASE("uniform draws stay in their interval and are not constant", "[random]") {
    Random r(1);
    double lo = 1, hi = 0, sum = 0;
    for (int i = 0; i < 100000; ++i) {
        const double u = r.uniform();
        REQUIRE(u >= 0.0);
        REQUIRE(u < 1.0);
        lo = std::min(lo, u);
        hi = std::max(hi, u);
        sum += u;
    }
    CHECK(lo < 0.001);
    CHECK(hi > 0.999);
    CHECK(sum / 100000 == Approx(0.5).margin(0.01));
    for (int i = 0; i < 1000; ++i) {
        const auto k = r.below(7);
        REQUIRE(k < 7);
    }
}

TEST_CASE("normal draws have mean 0 and variance 1", "[random]") {
    Random r(2);
    double sum = 0, sq = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const double z = r.normal();
        REQUIRE(std::isfinite(z));
        sum += z;
        sq += z * z;
    }
    CHECK(sum / n == Approx(0.0).margin(0.01));
    CHECK(sq / n == Approx(1.0).margin(0.02));
}

TEST_CASE("the same seed gives the same stream, another seed another", "[random]") {
    Random a(42), b(42), c(43);
    for (int i = 0; i < 100; ++i) {
        const double x = a.uniform();
        CHECK(x == b.uniform());
        (void)c;
    }
    Random d(42);
    bool differs = false;
    for (int i = 0; i < 10; ++i)
        differs |= d.next_u64() != c.next_u64();
    CHECK(differs);
}

TEST_CASE("hashes and seed derivation are fixed across platforms", "[random][seed]") {
    // FNV-1a 64 test vectors from the algorithm's published table.
    CHECK(fnv1a64("") == 0xcbf29ce484222325ULL);
    CHECK(fnv1a64("a") == 0xaf63dc4c8601ec8cULL);
    CHECK(fnv1a64("foobar") == 0x85944171f73967e8ULL);
    // SplitMix64 from state 0: the first output of Vigna's reference generator.
    CHECK(splitmix64(0) == 0xe220a8397b1dcdafULL);
    // derive_seed is a documented composition of the two; these values were computed once with
    // an independent Python implementation of the formula in random.hpp.
    CHECK(derive_seed(1, "sphere", "spso", 0) == 5878074873700909072ULL);
    CHECK(derive_seed(1, "sphere", "spso", 1) == 6641613932080795705ULL);
    CHECK(derive_seed(2026, "christmas-1", "pso", 9) == 7231969992349275849ULL);
    CHECK(derive_seed(1, "sphere", "spso", 0) != derive_seed(1, "sphere", "spso", 1));
    CHECK(derive_seed(1, "sphere", "spso", 0) != derive_seed(1, "sphere", "pso", 0));
    CHECK(derive_seed(1, "sphere", "spso", 0) != derive_seed(2, "sphere", "spso", 0));
}
