#include "starling/path_planning/scenario/scenario.hpp"

#include "starling/path_planning/cost/path_cost_term.hpp"

#include "starling/core/error.hpp"
#include "starling/experiment/yaml_reading.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

namespace starling::path_planning {

std::string to_string(CostMode mode) {
    return mode == CostMode::reference ? "reference" : "safe";
}
std::string to_string(Units units) {
    return units == Units::pixel ? "pixel" : "metre";
}

namespace {

namespace fs = std::filesystem;
using Where = ConfigLocation;

using yaml::check_keys;
using yaml::Range;
using yaml::require_map;

std::uint64_t whole(const YAML::Node& node, const Where& where, double min) {
    const double v = yaml::finite_real(node, where, {min});
    if (v != std::floor(v) || v > 9.0e15)
        throw ConfigError(where, fmt::format("expected a whole number, got {}", node.Scalar()));
    return std::uint64_t(v);
}

template <std::size_t N>
std::array<double, N> reals(const YAML::Node& node, const Where& where, const char* meaning) {
    if (!node.IsSequence() || node.size() != N)
        throw ConfigError(where, fmt::format("expected a list of {} numbers: {}", N, meaning));
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i)
        out[i] = yaml::finite_real(node[i], where.index(i));
    return out;
}

// latitude and longitude (WGS84 decimal degrees) of a mapping that has them.
GeographicPoint read_latitude_longitude(const YAML::Node& node, const Where& where,
                                        double latitude_limit = 90.0) {
    if (!node["latitude"] || !node["longitude"])
        throw ConfigError(where, "give both 'latitude' and 'longitude' (WGS84 decimal degrees)");
    return {yaml::finite_real(node["latitude"], where.child("latitude"),
                              {-latitude_limit, false, latitude_limit}),
            yaml::finite_real(node["longitude"], where.child("longitude"), {-180.0, false, 180.0})};
}

// A built-in terrain's origin. Within +-85 degrees: its local transverse Mercator needs it.
GeographicPoint geographic_point(const YAML::Node& node, const Where& where) {
    require_map(node, where);
    check_keys(node, {"latitude", "longitude"}, where);
    return read_latitude_longitude(node, where, 85.0);
}

struct Placement {
    double x = 0.0;
    double y = 0.0;
    std::optional<GeographicPoint> geographic;
};

// Where a mapping (a start, goal or threat) is: its x and y, or its latitude and longitude;
// `others` are the mapping's other keys.
Placement read_placement(const YAML::Node& node, const Where& where, std::set<std::string> others) {
    const bool geographic = node["latitude"] || node["longitude"];
    std::set<std::string> allowed = std::move(others);
    if (geographic)
        allowed.insert({"latitude", "longitude"});
    else
        allowed.insert({"x", "y"});
    check_keys(node, allowed, where);
    Placement p;
    if (geographic) {
        p.geographic = read_latitude_longitude(node, where);
        return p;
    }
    for (const char* key : {"x", "y"})
        if (!node[key])
            throw ConfigError(where, fmt::format("missing '{}' (or give latitude and longitude "
                                                 "instead of x and y)",
                                                 key));
    p.x = yaml::finite_real(node["x"], where.child("x"));
    p.y = yaml::finite_real(node["y"], where.child("y"));
    return p;
}

// start / goal: [x, y, height], {x, y, height} or {latitude, longitude, height}.
EndpointSpec parse_endpoint(const YAML::Node& node, const Where& where) {
    EndpointSpec e;
    if (node.IsSequence()) {
        const auto xyz = reals<3>(node, where, "x, y, height above ground");
        e.x = xyz[0];
        e.y = xyz[1];
        e.height = xyz[2];
        return e;
    }
    if (!node.IsMap())
        throw ConfigError(where,
                          "expected [x, y, height], {x, y, height} or {latitude, longitude, "
                          "height} (height above the ground, metres)");
    const Placement p = read_placement(node, where, {"height"});
    e.x = p.x;
    e.y = p.y;
    e.geographic = p.geographic;
    if (!node["height"]) throw ConfigError(where, "missing 'height' (metres above the ground)");
    e.height = yaml::finite_real(node["height"], where.child("height"));
    return e;
}

TerrainSpec parse_terrain(const YAML::Node& node, const Where& where, const fs::path& folder) {
    require_map(node, where);
    TerrainSpec t;
    const std::string type = node["type"] ? yaml::scalar(node["type"], where.child("type")) : "";
    const Range positive{0.0, true};
    if (type == "dem") {
        check_keys(node, {"type", "file", "nodata_height", "band"}, where);
        if (!node["file"]) throw ConfigError(where, "a 'dem' terrain needs 'file' (a GeoTIFF)");
        const fs::path file = yaml::scalar(node["file"], where.child("file"));
        t.kind = TerrainKind::dem;
        t.dem = (file.is_absolute() ? file : folder / file).lexically_normal();
        if (node["nodata_height"])
            t.nodata_height =
                yaml::finite_real(node["nodata_height"], where.child("nodata_height"));
        if (node["band"]) t.band = yaml::scalar(node["band"], where.child("band"));
    } else if (type == "synthetic") {
        check_keys(node,
                   {"type", "seed", "width", "depth", "resolution", "base", "relief", "origin"},
                   where);
        t.kind = TerrainKind::synthetic;
        auto& s = t.synthetic;
        if (node["seed"]) s.seed = whole(node["seed"], where.child("seed"), 0.0);
        if (node["width"])
            s.width = yaml::finite_real(node["width"], where.child("width"), positive);
        if (node["depth"])
            s.depth = yaml::finite_real(node["depth"], where.child("depth"), positive);
        if (node["resolution"])
            s.resolution =
                yaml::finite_real(node["resolution"], where.child("resolution"), positive);
        if (node["base"]) s.base = yaml::finite_real(node["base"], where.child("base"));
        if (node["relief"])
            s.relief = yaml::finite_real(node["relief"], where.child("relief"), {0.0});
        if (node["origin"]) s.origin = geographic_point(node["origin"], where.child("origin"));
    } else if (type == "flat") {
        check_keys(node, {"type", "height", "width", "depth", "resolution", "origin"}, where);
        t.kind = TerrainKind::flat;
        auto& f = t.flat;
        if (node["height"]) f.height = yaml::finite_real(node["height"], where.child("height"));
        if (node["width"])
            f.width = yaml::finite_real(node["width"], where.child("width"), positive);
        if (node["depth"])
            f.depth = yaml::finite_real(node["depth"], where.child("depth"), positive);
        if (node["resolution"])
            f.resolution =
                yaml::finite_real(node["resolution"], where.child("resolution"), positive);
        if (node["origin"]) f.origin = geographic_point(node["origin"], where.child("origin"));
    } else {
        throw ConfigError(where.child("type"),
                          type.empty() ? "missing; expected one of: dem, synthetic, flat"
                                       : fmt::format("unknown terrain type '{}'; expected one "
                                                     "of: dem, synthetic, flat",
                                                     type));
    }
    return t;
}

ThreatSpec parse_threat(const YAML::Node& node, const Where& where) {
    require_map(node, where);
    ThreatSpec t;
    const Placement p = read_placement(node, where, {"radius", "height"});
    t.x = p.x;
    t.y = p.y;
    t.geographic = p.geographic;
    if (!node["radius"]) throw ConfigError(where, "a threat needs 'radius'");
    t.radius = yaml::finite_real(node["radius"], where.child("radius"), {0.0, true});
    if (node["height"] && !node["height"].IsNull())
        t.height = yaml::finite_real(node["height"], where.child("height"), {0.0, true});
    return t;
}

// `weights`: by term name ({length: 5, threats: 1, ...}), or the paper's list [b1, b2, b3, b4].
// Names are checked against the terms when the model is built.
std::vector<WeightRequest> parse_weights(const YAML::Node& node, const Where& where) {
    std::vector<WeightRequest> out;
    const auto weight = [&](const YAML::Node& value, const Where& at) {
        return yaml::finite_real(value, at, {0.0});
    };
    if (node.IsSequence()) {
        const auto& names = paper_term_names();
        if (node.size() != names.size())
            throw ConfigError(where,
                              fmt::format("expected the paper's four weights [b1, b2, b3, b4] "
                                          "(length, threats, altitude, smoothness) or a "
                                          "map by term name; got a list of {}",
                                          node.size()));
        for (std::size_t i = 0; i < names.size(); ++i)
            out.push_back({names[i], weight(node[i], where.index(i)), where.index(i)});
        return out;
    }
    if (!node.IsMap())
        throw ConfigError(where,
                          "expected a map of weights by term name ({length: 5, threats: "
                          "1, ...}) or the list [b1, b2, b3, b4]");
    for (const auto& item : node) {
        const std::string name = yaml::key_text(item.first, where);
        out.push_back({name, weight(item.second, where.child(name)), where.child(name)});
    }
    return out;
}

// `terms`: a list of term names, or of maps {name: ..., its parameters}.
std::vector<TermRequest> parse_terms(const YAML::Node& node, const Where& where) {
    if (!node.IsSequence())
        throw ConfigError(where,
                          "expected a list of cost terms (names, or maps with 'name' and "
                          "the term's parameters)");
    std::vector<TermRequest> out;
    for (std::size_t i = 0; i < node.size(); ++i) {
        const Where at = where.index(i);
        const YAML::Node entry = node[i];
        if (entry.IsScalar()) {
            out.push_back({yaml::scalar(entry, at), YAML::Node(), at});
            continue;
        }
        require_map(entry, at);
        if (!entry["name"]) throw ConfigError(at, "a cost term needs 'name'");
        out.push_back({yaml::scalar(entry["name"], at.child("name")), entry, at});
    }
    return out;
}

CostSettings parse_cost(const YAML::Node& node, const Where& where) {
    require_map(node, where);
    check_keys(node,
               {"weights", "terms", "drone_size", "danger_distance", "turn_weight", "climb_weight",
                "turn_threshold", "climb_threshold", "ground_clearance"},
               where);
    CostSettings c;
    if (node["weights"]) c.weights = parse_weights(node["weights"], where.child("weights"));
    if (node["terms"]) c.terms = parse_terms(node["terms"], where.child("terms"));
    const Range nonnegative{0.0};
    if (node["drone_size"])
        c.drone_size =
            yaml::finite_real(node["drone_size"], where.child("drone_size"), nonnegative);
    if (node["danger_distance"])
        c.danger_distance =
            yaml::finite_real(node["danger_distance"], where.child("danger_distance"), nonnegative);
    if (node["turn_weight"])
        c.turn_weight =
            yaml::finite_real(node["turn_weight"], where.child("turn_weight"), nonnegative);
    if (node["climb_weight"])
        c.climb_weight =
            yaml::finite_real(node["climb_weight"], where.child("climb_weight"), nonnegative);
    if (node["turn_threshold"])
        c.turn_threshold = yaml::finite_real(node["turn_threshold"], where.child("turn_threshold"),
                                             {0.0, false, 180.0});
    if (node["climb_threshold"])
        c.climb_threshold = yaml::finite_real(node["climb_threshold"],
                                              where.child("climb_threshold"), {0.0, false, 180.0});
    if (node["ground_clearance"])
        c.ground_clearance = yaml::finite_real(node["ground_clearance"],
                                               where.child("ground_clearance"), nonnegative);
    return c;
}

}  // namespace

// Long but flat: the top-level keys in the order docs/scenarios.md gives them, each read by
// its own function or in a few lines.
Scenario load_scenario(const std::filesystem::path& path) {
    const fs::path file = fs::absolute(path).lexically_normal();
    const Where top{file.string(), ""};
    const YAML::Node root = yaml::load_file(file, "scenario file");
    if (!root || root.IsNull()) throw ConfigError(top, "the scenario file is empty");
    require_map(root, top);
    check_keys(root,
               {"name", "description", "mode", "units", "terrain", "start", "goal", "nodes",
                "altitude", "threats", "cost"},
               top);

    Scenario s;
    s.file = file;
    s.name = root["name"] ? yaml::scalar(root["name"], top.child("name")) : file.stem().string();
    if (root["description"])
        s.description = yaml::scalar(root["description"], top.child("description"));
    if (root["mode"]) {
        const std::string mode = yaml::scalar(root["mode"], top.child("mode"));
        if (mode == "reference")
            s.mode = CostMode::reference;
        else if (mode == "safe")
            s.mode = CostMode::safe;
        else
            throw ConfigError(top.child("mode"),
                              fmt::format("unknown mode '{}'; expected reference or safe", mode));
    }
    if (root["units"]) {
        const std::string units = yaml::scalar(root["units"], top.child("units"));
        if (units == "pixel")
            s.units = Units::pixel;
        else if (units == "metre")
            s.units = Units::metre;
        else
            throw ConfigError(top.child("units"),
                              fmt::format("unknown units '{}'; expected metre or pixel", units));
    }
    if (root["terrain"])
        s.terrain = parse_terrain(root["terrain"], top.child("terrain"), file.parent_path());
    for (const char* key : {"start", "goal"})
        if (!root[key])
            throw ConfigError(top, fmt::format("missing key '{}' ([x, y, height above ground] "
                                               "or {{latitude, longitude, height}})",
                                               key));
    s.start = parse_endpoint(root["start"], top.child("start"));
    s.goal = parse_endpoint(root["goal"], top.child("goal"));
    if (root["nodes"]) s.nodes = std::size_t(whole(root["nodes"], top.child("nodes"), 3.0));
    if (root["altitude"]) {
        const auto where = top.child("altitude");
        const YAML::Node a = root["altitude"];
        require_map(a, where);
        check_keys(a, {"min", "max"}, where);
        if (a["min"]) s.altitude_min = yaml::finite_real(a["min"], where.child("min"), {0.0});
        if (a["max"]) s.altitude_max = yaml::finite_real(a["max"], where.child("max"), {0.0});
        if (!(s.altitude_max > s.altitude_min))
            throw ConfigError(where, fmt::format("max ({}) must be greater than min ({})",
                                                 s.altitude_max, s.altitude_min));
    }
    if (root["threats"] && !root["threats"].IsNull()) {
        const auto where = top.child("threats");
        if (!root["threats"].IsSequence()) throw ConfigError(where, "expected a list of threats");
        for (std::size_t i = 0; i < root["threats"].size(); ++i)
            s.threats.push_back(parse_threat(root["threats"][i], where.index(i)));
    }
    if (root["cost"]) {
        if (s.mode == CostMode::reference)
            throw ConfigError(top.child("cost"),
                              "reference mode fixes every cost constant to the public code's "
                              "(weights 5 1 10 1, drone size 1, danger distance 10, 45 degree "
                              "thresholds) and has no other terms; remove 'cost' or use "
                              "mode: safe");
        s.cost = parse_cost(root["cost"], top.child("cost"));
        s.cost_given = true;
    }
    return s;
}

}  // namespace starling::path_planning
