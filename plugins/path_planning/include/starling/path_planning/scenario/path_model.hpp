#pragma once
// The model a cost mode evaluates: a scenario resolved for one mode and one number of nodes,
// with its terrain loaded, every position converted to the mode's units (reference: pixels,
// safe: metres), and start and goal checked before any optimizer runs.

#include "starling/path_planning/cost/path_cost_term.hpp"
#include "starling/path_planning/scenario/scenario.hpp"

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace starling::path_planning {

// A threat in the mode's units.
struct Threat {
    double x = 0.0;
    double y = 0.0;
    double radius = 0.0;
    std::optional<double> height;  // top above the ground at its centre, metres
    std::optional<double> top;     // top as an absolute altitude (ground at centre + height)
};

struct PathModel {
    CostMode mode = CostMode::safe;
    std::shared_ptr<const Terrain> terrain;
    std::filesystem::path scenario_file;
    std::string scenario_name;
    Units scenario_units = Units::metre;
    std::size_t nodes = 12;  // path points including start and goal
    // x, y in the mode's units, then the height above ground in metres.
    std::array<double, 3> start{};
    std::array<double, 3> goal{};
    // Map limits in the mode's units (reference: [1, columns] x [1, rows]).
    double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
    double altitude_min = 100.0;  // height above ground, metres
    double altitude_max = 200.0;
    std::vector<Threat> threats;
    double drone_size = 1.0;        // mode's horizontal units
    double danger_distance = 10.0;  // mode's horizontal units
    double turn_weight = 1.0;
    double climb_weight = 1.0;
    double turn_threshold = 45.0;  // degrees
    double climb_threshold = 45.0;
    double ground_clearance = 1.0;  // metres (safe mode)
    // Safe mode: the cost's terms in order, weighted (resolve_cost_terms); empty in reference
    // mode, whose cost is the public code's frozen block.
    std::vector<WeightedTerm> terms;
    // With many threats, look them up through a grid (threat_grid.hpp); false keeps the linear
    // scan over every threat (the same answers bit for bit: for tests and benchmarks).
    bool threat_index = true;

    // N, the waypoints between start and goal (the decision points); the path has N + 2 points.
    std::size_t waypoints() const { return nodes - 2; }
    std::string xy_unit() const { return mode == CostMode::reference ? "px" : "m"; }
    // The ground under a map point as this mode looks it up: reference, the nearest pixel in
    // float32 (nullopt off the grid); safe, bilinear (nullopt off the map).
    std::optional<double> ground(double x, double y) const;
    // Absolute altitude of a point given its height above ground, as this mode computes it
    // (reference: the float32 sum of the public code).
    std::optional<double> altitude(double x, double y, double height_above_ground) const;
};

// The public code's constants, which reference mode always uses.
CostSettings reference_cost_settings();

// Resolves `scenario` for `mode` (nullopt: the scenario's own) and `nodes` (0: the scenario's
// own). Loads the terrain (DEM: metric grid for safe mode, the raster as stored for reference
// mode). Throws starling::ConfigError naming the scenario file and key when start or goal lies
// off the map, inside a threat or below the ground, or when the units cannot be converted.
// Safe mode's cost terms are looked up in `registry` (null: the plugin's own terms).
std::shared_ptr<const PathModel> build_path_model(const Scenario& scenario,
                                                  std::optional<CostMode> mode = std::nullopt,
                                                  std::size_t nodes = 0,
                                                  const Registry* registry = nullptr);

// Loads the terrain a scenario names, for a mode.
std::shared_ptr<const Terrain> load_scenario_terrain(const Scenario& scenario, CostMode mode);

}  // namespace starling::path_planning
