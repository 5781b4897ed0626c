// The scenario reader: YAML bytes to a Scenario (load_scenario) and, on built-in terrain small
// enough to make quickly, to a resolved path model (endpoints, threats, units).

#include "fuzz_support.hpp"

#include "starling/path_planning/scenario/path_model.hpp"
#include "starling/path_planning/scenario/scenario.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace starling;
    using namespace starling::path_planning;
    const auto file =
        fuzz::scratch_file({reinterpret_cast<const char*>(data), size}, "scenario.yaml");
    fuzz::refusals_only([&] {
        const Scenario s = load_scenario(file);
        STARLING_FUZZ_CHECK(s.nodes >= 3);
        STARLING_FUZZ_CHECK(s.altitude_max > s.altitude_min);
        for (const ThreatSpec& t : s.threats)
            STARLING_FUZZ_CHECK(t.radius > 0.0 && std::isfinite(t.radius));
        double pixels = 0.0;
        if (s.terrain.kind == TerrainKind::flat)
            pixels = (s.terrain.flat.width / s.terrain.flat.resolution) *
                     (s.terrain.flat.depth / s.terrain.flat.resolution);
        else if (s.terrain.kind == TerrainKind::synthetic)
            pixels = (s.terrain.synthetic.width / s.terrain.synthetic.resolution) *
                     (s.terrain.synthetic.depth / s.terrain.synthetic.resolution);
        else
            return;                                       // DEMs: fuzz/harnesses/dem_loader.cpp
        if (pixels > 250000.0 || s.nodes > 2000) return;  // valid, only slow to build
        const auto model = build_path_model(s, std::nullopt, 0);
        STARLING_FUZZ_CHECK(model->nodes >= 3);
        for (double v : {model->start[0], model->start[1], model->goal[0], model->goal[1]})
            STARLING_FUZZ_CHECK(std::isfinite(v));
    });
    return 0;
}
