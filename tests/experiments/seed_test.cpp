// A run's seed must be the same on every platform, compiler and standard library, or the
// published results of an experiment could not be re-run. The expected values were computed
// once, independently of this code, by /usr/bin/python3 implementing the formula documented in
// random.hpp and docs/experiments.md with Python's arbitrary-precision integers masked to 64
// bits:
//   fnv(s):  h = 0xcbf29ce484222325; for byte c: h = ((h ^ c) * 0x100000001b3) mod 2^64
//   sm(x):   x += 0x9E3779B97F4A7C15; x = (x ^ x>>30) * 0xBF58476D1CE4E5B9;
//            x = (x ^ x>>27) * 0x94D049BB133111EB; x ^ x>>31   (all mod 2^64)
//   seed = sm(sm(sm(sm(base ^ 0x9E3779B97F4A7C15) ^ fnv(problem)) ^ fnv(algorithm)) ^ run)

#include "experiment_fixtures.hpp"

#include "starling/core/random.hpp"

#include <catch2/catch.hpp>

using namespace starling;

TEST_CASE("the hash parts match their published test vectors", "[experiments][seed]") {
    // FNV-1a 64: the offset basis for "", 0xaf63dc4c8601ec8c for "a" (the FNV reference).
    CHECK(fnv1a64("") == 14695981039346656037ULL);
    CHECK(fnv1a64("a") == 0xaf63dc4c8601ec8cULL);
    // SplitMix64 from state 0: its first output is 0xe220a8397b1dcdaf (Vigna's reference code).
    CHECK(splitmix64(0) == 0xe220a8397b1dcdafULL);
}

TEST_CASE("derive_seed gives the documented values", "[experiments][seed]") {
    CHECK(derive_seed(1, "christmas-1", "spso", 0) == 8306133942051815407ULL);
    CHECK(derive_seed(1, "christmas-1", "spso", 9) == 11776044610191919223ULL);
    CHECK(derive_seed(20210521, "christmas-8", "qpso", 3) == 18028941083263553809ULL);
    CHECK(derive_seed(0, "sphere", "pso", 0) == 11437852656865539881ULL);
    CHECK(derive_seed(~0ULL, "", "", ~0ULL) == 11331295475273640461ULL);
    CHECK(derive_seed(7, "sphere-5", "spso", 1) == 12416849946040355765ULL);
}

TEST_CASE("every cell of the run matrix gets the seed of its labels", "[experiments][seed]") {
    const Registry registry = testing::test_registry();
    const Experiment e = testing::parse_text(R"(
seed: 20210521
runs: 4
problems: [{name: quadratic, label: christmas-8}]
algorithms: [{name: pso, label: qpso}]
)",
                                             registry);
    const auto runs = expand_runs(e);
    REQUIRE(runs.size() == 4);
    CHECK(runs[3].seed == 18028941083263553809ULL);
    for (const auto& r : runs)
        CHECK(r.seed == derive_seed(20210521, "christmas-8", "qpso", r.run));
}
