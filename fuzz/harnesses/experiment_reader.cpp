// The experiment reader: YAML bytes to a validated experiment (load_experiment), then every
// problem, algorithm and encoding built from it (check_experiment), as `starling run --check`.

#include "fuzz_support.hpp"

#include "starling/algorithms/register.hpp"
#include "starling/core/encodings/register.hpp"
#include "starling/experiment/experiment.hpp"
#include "starling/experiment/runner.hpp"
#include "starling/path_planning/register.hpp"
#include "starling/problems/register.hpp"

#include <cstdlib>

namespace {

const starling::Registry& registry() {
    static const starling::Registry r = [] {
        starling::Registry built;
        starling::encodings::register_components(built);
        starling::algorithms::register_components(built);
        starling::problems::register_components(built);
        starling::path_planning::register_components(built);
        return built;
    }();
    return r;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    setenv("STARLING_MEMORY_LIMIT", "1e9", 1);  // a fuzzer's budget, not the machine's
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace starling;
    const auto file =
        fuzz::scratch_file({reinterpret_cast<const char*>(data), size}, "experiment.yaml");
    fuzz::refusals_only([&] {
        const Experiment e = load_experiment(file, registry());
        STARLING_FUZZ_CHECK(!e.problems.empty() && !e.algorithms.empty());
        STARLING_FUZZ_CHECK(e.runs >= 1 && e.trace_every >= 1);
        check_experiment(e, registry());
        // As the manifest is written (framework/src/experiment/runner.cpp): any bytes in a label or
        // a name are replaced, never an exception (found by this harness).
        (void)to_json(e).dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
    });
    return 0;
}
