// Limits before allocation: a population, a run matrix or a trace too large for this machine is
// a ConfigError naming the key, the value and the memory it would need, raised before any run
// starts; a trace of a run of any length stays bounded.

#include "experiment_fixtures.hpp"

#include "starling/core/memory_limits.hpp"
#include "starling/core/observer.hpp"
#include "starling/experiment/runner.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>

using namespace starling;
using starling::testing::parse_text;
using starling::testing::test_registry;

namespace {

// STARLING_MEMORY_LIMIT for the life of a test.
struct MemoryLimit {
    explicit MemoryLimit(const char* bytes) { setenv("STARLING_MEMORY_LIMIT", bytes, 1); }
    ~MemoryLimit() { unsetenv("STARLING_MEMORY_LIMIT"); }
};

std::string check_error(const std::string& text) {
    try {
        const Experiment e = parse_text(text, test_registry(), "configs/experiments/big.yaml");
        check_experiment(e, test_registry());
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST_CASE("a population too large for memory is refused before any run, naming the key",
          "[experiments][limits]") {
    const MemoryLimit limit("1e9");
    // 10^7 particles x 100 coordinates x 8 copies x 8 bytes = 64 GB.
    const std::string e = check_error(
        "problems: [{name: quadratic, dimension: 100}]\n"
        "algorithms: [pso, {name: de, population: 10000000}]\n");
    CHECK_THAT(e, Catch::Contains("configs/experiments/big.yaml") &&
                      Catch::Contains("algorithms[1].population") &&
                      Catch::Contains("population 10000000 x 100 coordinates") &&
                      Catch::Contains("64 GB") && Catch::Contains("this machine has 1 GB") &&
                      Catch::Contains("lower population"));
    // The same population on a small problem fits: 10^4 x 4 x 64 bytes.
    CHECK(check_error("problems: [quadratic]\nalgorithms: [{name: de, population: 10000}]\n") ==
          "no error");
}

TEST_CASE("the physical memory is known and the limit variable only lowers it",
          "[experiments][limits]") {
    const std::uint64_t machine = memory_limit_bytes();
    CHECK(machine > 100'000'000);  // any machine that builds starling
    {
        const MemoryLimit limit("5e8");
        CHECK(memory_limit_bytes() == 500'000'000);
    }
    {
        const MemoryLimit limit("1e30");
        CHECK(memory_limit_bytes() == machine);
    }
    CHECK(human_bytes(640e12) == "640 TB");
    CHECK(human_bytes(999) == "999 bytes");
}

TEST_CASE("a run matrix beyond ten million runs is refused at 'runs'", "[experiments][limits]") {
    const std::string e = check_error(
        "runs: 4000000\nproblems: [quadratic, {name: quadratic, label: q2}]\n"
        "algorithms: [pso, de]\n");
    CHECK_THAT(e, Catch::Contains("'runs'") &&
                      Catch::Contains("4000000 x 2 problems x 2 "
                                      "algorithms") &&
                      Catch::Contains("at most 10000000"));
}

TEST_CASE("a trace never holds more than its capacity, whatever the run's length",
          "[experiments][limits]") {
    TraceRecorder trace(3, 16);
    const std::uint64_t last = 1'000'001;
    for (std::uint64_t i = 0; i <= last; ++i)
        trace.on_iteration({i, 10 * i, 1.0 / double(i + 1), 0.0});
    const std::uint64_t stride = trace.stride();
    const auto points = trace.take();
    CHECK(points.size() <= 17);
    CHECK(points.size() >= 8);
    CHECK(points.front().iteration == 0);
    CHECK(points.back().iteration == last);
    CHECK(points.back().evaluations == 10 * last);
    // The stride is trace_every doubled, and every kept point but the last is on it.
    CHECK(stride % 3 == 0);
    CHECK(((stride / 3) & (stride / 3 - 1)) == 0);
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
        CHECK(points[k].iteration % stride == 0);
        if (k > 0) CHECK(points[k].iteration == points[k - 1].iteration + stride);
    }
}

TEST_CASE("a short trace is thinned exactly as trace_every says", "[experiments][limits]") {
    TraceRecorder trace(4);
    for (std::uint64_t i = 0; i <= 10; ++i)
        trace.on_iteration({i, i, 0.0, 0.0});
    std::vector<std::uint64_t> kept;
    for (const TracePoint& p : trace.take())
        kept.push_back(p.iteration);
    CHECK(kept == std::vector<std::uint64_t>{0, 4, 8, 10});
}
