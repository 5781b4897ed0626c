#pragma once
// A scenario file (YAML, configs/scenarios/*.yaml): terrain, start, goal, threats, altitude band
// and cost settings, exactly as the user wrote them (in the scenario's own units). The format is
// described in docs/scenarios.md; path_model.hpp turns a scenario into the model a cost mode
// evaluates.

#include "starling/core/error.hpp"
#include "starling/path_planning/terrain/terrain.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace starling::path_planning {

// reference: the public MATLAB code's cost, bit for bit (pixel units, its constants).
// safe: the paper's equations in metres plus the checks a real flight needs.
enum class CostMode { reference, safe };
std::string to_string(CostMode mode);

// Horizontal units of a scenario's positions and lengths (x, y, radius, drone size, danger
// distance). Heights are always metres.
enum class Units { metre, pixel };
std::string to_string(Units units);

struct TerrainSpec {
    TerrainKind kind = TerrainKind::synthetic;
    std::filesystem::path dem;            // DEM: the file, resolved against the scenario's folder
    std::optional<double> nodata_height;  // DEM: fill height for nodata pixels; unset refuses them
    std::string band;                     // DEM: the band of heights by name; empty: the only one
    SyntheticTerrainOptions synthetic;
    FlatTerrainOptions flat;
};

// An end of the path as the scenario gives it: x and y in the scenario's units, or WGS84
// latitude/longitude (`geographic`; x and y are then unused), and the height above the ground in
// metres.
struct EndpointSpec {
    double x = 0.0;
    double y = 0.0;
    std::optional<GeographicPoint> geographic;
    double height = 0.0;
};

// A vertical cylinder the path must keep clear of, centred on (x, y) in the scenario's units or
// on `geographic`. radius: scenario units. height: its top above the ground at its centre, in
// metres; none means it reaches up without limit (as in the paper).
struct ThreatSpec {
    double x = 0.0;
    double y = 0.0;
    std::optional<GeographicPoint> geographic;
    double radius = 0.0;
    std::optional<double> height;
};

// A cost term as a scenario asks for it (an entry of `cost: terms:`; listing one of the paper's
// four sets its parameters), and a weight as a scenario gives it (`cost: weights:`, by term
// name, or the list [b1, b2, b3, b4] of the paper's four). Resolved against the registry's
// terms when the model is built (path_path_cost_term.hpp).
struct TermRequest {
    std::string name;
    YAML::Node parameters;  // the entry (a map: its keys but `name` are the parameters), or null
    ConfigLocation where;
};
struct WeightRequest {
    std::string name;
    double value = 1.0;
    ConfigLocation where;
};

// The cost's constants (the paper's D, S, a1, a2), its terms and weights, and the safe mode's
// extras. Reference mode fixes all of them to the public code's values.
struct CostSettings {
    std::vector<WeightRequest> weights;  // only those the scenario gives; the rest: defaults
    std::vector<TermRequest> terms;      // beyond the paper's four, or setting their parameters
    double drone_size = 1.0;             // D, scenario units
    double danger_distance = 10.0;       // S, scenario units
    double turn_weight = 1.0;            // a1
    double climb_weight = 1.0;           // a2
    double turn_threshold = 0.0;         // degrees: smaller turning angles cost nothing
    double climb_threshold = 0.0;        // degrees: smaller changes of climb angle cost nothing
    // Least height above ground anywhere along a segment, metres; none: the drone size.
    std::optional<double> ground_clearance;
};

struct Scenario {
    std::filesystem::path file;  // absolute
    std::string name;            // the file's stem unless the file says otherwise
    std::string description;
    CostMode mode = CostMode::safe;
    Units units = Units::metre;
    TerrainSpec terrain;
    EndpointSpec start;
    EndpointSpec goal;
    std::size_t nodes = 12;       // path points including start and goal (the paper's n)
    double altitude_min = 100.0;  // h_min, metres above ground
    double altitude_max = 200.0;  // h_max
    std::vector<ThreatSpec> threats;
    CostSettings cost;
    bool cost_given = false;  // the file has a `cost` section
};

// Reads and checks a scenario file. Every problem is a starling::ConfigError naming the file
// and the key: a missing file, invalid YAML, an unknown key, a value of the wrong type or
// range. (Start and goal are checked against the terrain and threats by build_path_model.)
Scenario load_scenario(const std::filesystem::path& file);

}  // namespace starling::path_planning
