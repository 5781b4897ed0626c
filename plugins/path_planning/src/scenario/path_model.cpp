#include "starling/path_planning/scenario/path_model.hpp"

#include "starling/core/error.hpp"
#include "starling/path_planning/terrain/geographic_frame.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace starling::path_planning {

namespace {

using Where = ConfigLocation;

// Converts a scenario's horizontal positions and lengths into a mode's units. The two frames
// are related through the north-up grid of square pixels (see georeference.hpp).
class UnitConversion {
  public:
    UnitConversion(const Scenario& s, CostMode mode, const Terrain& t) {
        const Where where{s.file.string(), "units"};
        const bool wants_pixels = mode == CostMode::reference;
        const bool has_pixels = s.units == Units::pixel;
        if (wants_pixels == has_pixels) return;  // identity
        if (has_pixels && t.georeference().warped)
            throw ConfigError(where,
                              "this scenario is in pixels of its DEM, but the DEM is not a "
                              "north-up grid in a metric CRS (it had to be warped), so its "
                              "pixels cannot be turned into metres; give the scenario in metres");
        if (!has_pixels && !t.metric())
            throw ConfigError(where,
                              "this scenario is in metres, but reference mode works in the "
                              "DEM's pixels and this DEM's pixels are not a metric north-up "
                              "grid (geographic or rotated); give the scenario in pixels");
        if (std::abs(t.spacing_x() - t.spacing_y()) > 1e-9 * t.spacing_x())
            throw ConfigError(where, fmt::format("converting between pixels and metres needs "
                                                 "square pixels; the terrain's are {} x {}",
                                                 t.spacing_x(), t.spacing_y()));
        identity_ = false;
        to_metres_ = has_pixels;
        spacing_ = t.spacing_x();
        rows_ = double(t.rows());
    }

    std::array<double, 2> point(double x, double y) const {
        if (identity_) return {x, y};
        if (to_metres_) return {(x - 1.0) * spacing_, (rows_ - y) * spacing_};
        return {x / spacing_ + 1.0, rows_ - y / spacing_};
    }
    double length(double l) const {
        if (identity_) return l;
        return to_metres_ ? l * spacing_ : l / spacing_;
    }

  private:
    bool identity_ = true;
    bool to_metres_ = true;
    double spacing_ = 1.0;
    double rows_ = 0.0;
};

std::string describe_position(const std::array<double, 3>& p, const std::string& unit,
                              const std::optional<GeographicPoint>& given) {
    const std::string place =
        given ? fmt::format("latitude {:.8f}, longitude {:.8f} (map {:.6g} {}, {:.6g} {})",
                            given->latitude, given->longitude, p[0], unit, p[1], unit)
              : fmt::format("{:.6g} {}, {:.6g} {}", p[0], unit, p[1], unit);
    return fmt::format("({}, {:.6g} m above ground)", place, p[2]);
}

// Turns the scenario's geographic positions into the mode's plane; built only when a scenario
// uses latitude/longitude, so that terrain with no place on Earth stays usable otherwise.
class GeographicInput {
  public:
    GeographicInput(const Terrain& terrain, CostMode mode, std::string file)
        : terrain_(terrain), mode_(mode), file_(std::move(file)) {}

    std::array<double, 2> plane(const GeographicPoint& point, const std::string& key) {
        try {
            if (!frame_) frame_.emplace(terrain_, mode_);
            return frame_->to_plane(point);
        } catch (const ConfigError&) {
            throw;
        } catch (const Error& e) {
            throw ConfigError({file_, key}, e.what());
        }
    }

  private:
    const Terrain& terrain_;
    CostMode mode_;
    std::string file_;
    std::optional<GeographicFrame> frame_;
};

void check_endpoint(const PathModel& m, const std::array<double, 3>& p, const Where& where,
                    const std::optional<GeographicPoint>& given) {
    const std::string unit = m.xy_unit();
    const auto describe_point = [&](const std::array<double, 3>& q, const std::string& u) {
        return describe_position(q, u, given);
    };
    if (!(p[0] >= m.x_min && p[0] <= m.x_max && p[1] >= m.y_min && p[1] <= m.y_max))
        throw ConfigError(where,
                          fmt::format("{} lies off the {}: x must be within [{:.6g}, {:.6g}] "
                                      "and y within [{:.6g}, {:.6g}] {} in {} mode",
                                      describe_point(p, unit),
                                      m.terrain->origin().kind == TerrainKind::dem ? "DEM" : "map",
                                      m.x_min, m.x_max, m.y_min, m.y_max, unit, to_string(m.mode)));
    if (!(p[2] > 0.0))
        throw ConfigError(where, fmt::format("{} is not above the ground: its height above "
                                             "ground must be > 0",
                                             describe_point(p, unit)));
    if (m.mode == CostMode::safe && p[2] < m.ground_clearance)
        throw ConfigError(where, fmt::format("{} is closer to the ground than the ground "
                                             "clearance ({} m)",
                                             describe_point(p, unit), m.ground_clearance));
    const double altitude = m.altitude(p[0], p[1], p[2]).value_or(0.0);
    for (std::size_t i = 0; i < m.threats.size(); ++i) {
        const Threat& t = m.threats[i];
        const double d = std::hypot(p[0] - t.x, p[1] - t.y);
        if (d > t.radius + m.drone_size) continue;
        if (m.mode == CostMode::safe && t.top && altitude > *t.top + m.drone_size) continue;
        throw ConfigError(where,
                          fmt::format("{} lies inside threat {} (centre ({:.6g}, {:.6g}) {}, "
                                      "radius {:.6g} plus the drone size {:.6g}): it is {:.6g} {} "
                                      "from the centre",
                                      describe_point(p, unit), i + 1, t.x, t.y, unit, t.radius,
                                      m.drone_size, d, unit));
    }
}

// A threat in the mode's units: its centre `xy` and radius already converted; refused when
// given in degrees far off the map; its top from the ground at its centre.
Threat place_threat(const ThreatSpec& spec, std::array<double, 2> xy, double radius,
                    const PathModel& m, const Where& where) {
    Threat threat;
    threat.x = xy[0];
    threat.y = xy[1];
    threat.radius = radius;
    if (spec.geographic) {
        // A centre given in degrees far off the map is a mistake (latitude and longitude
        // swapped, a sign lost), not a threat: it could not touch the path.
        const double dx = std::max({m.x_min - threat.x, 0.0, threat.x - m.x_max});
        const double dy = std::max({m.y_min - threat.y, 0.0, threat.y - m.y_max});
        if (std::hypot(dx, dy) > threat.radius)
            throw ConfigError(
                where,
                fmt::format("threat at latitude {:.8f}, longitude {:.8f} (map {:.6g}, {:.6g} "
                            "{}) lies outside the {} by more than its radius",
                            spec.geographic->latitude, spec.geographic->longitude, threat.x,
                            threat.y, m.xy_unit(),
                            m.terrain->origin().kind == TerrainKind::dem ? "DEM" : "map"));
    }
    threat.height = spec.height;
    if (spec.height) {
        // The ground at the centre, with the centre clamped onto the map.
        const double cx = std::clamp(threat.x, m.x_min, m.x_max);
        const double cy = std::clamp(threat.y, m.y_min, m.y_max);
        threat.top = m.ground(cx, cy).value_or(0.0) + *spec.height;
    }
    return threat;
}

// The map's limits in the mode's units (reference: [1, columns] x [1, rows] pixels).
void set_map_limits(PathModel& m, const Terrain& t) {
    if (m.mode == CostMode::reference) {
        m.x_min = 1.0;
        m.x_max = double(t.columns());
        m.y_min = 1.0;
        m.y_max = double(t.rows());
    } else {
        m.x_min = 0.0;
        m.x_max = t.width();
        m.y_min = 0.0;
        m.y_max = t.depth();
    }
}

// The cost's constants in the mode's units. Reference mode's are already in pixels (the public
// code's); a scenario's own are in its units.
void apply_cost_settings(PathModel& m, const CostSettings& c, const UnitConversion& convert) {
    const bool reference = m.mode == CostMode::reference;
    m.drone_size = reference ? c.drone_size : convert.length(c.drone_size);
    m.danger_distance = reference ? c.danger_distance : convert.length(c.danger_distance);
    m.turn_weight = c.turn_weight;
    m.climb_weight = c.climb_weight;
    m.turn_threshold = c.turn_threshold;
    m.climb_threshold = c.climb_threshold;
    m.ground_clearance = c.ground_clearance.value_or(m.drone_size);
}

}  // namespace

std::optional<double> PathModel::ground(double x, double y) const {
    if (mode == CostMode::reference) {
        float h = 0.0f;
        if (!terrain->nearest_pixel(x, y, h)) return std::nullopt;
        return double(h);
    }
    if (!terrain->inside_map(x, y)) return std::nullopt;
    return terrain->height_at(x, y);
}

std::optional<double> PathModel::altitude(double x, double y, double height_above_ground) const {
    if (mode == CostMode::reference) {
        float h = 0.0f;
        if (!terrain->nearest_pixel(x, y, h)) return std::nullopt;
        return double(float(height_above_ground) + h);  // the public code's single precision
    }
    const auto g = ground(x, y);
    if (!g) return std::nullopt;
    return height_above_ground + *g;
}

CostSettings reference_cost_settings() {
    CostSettings c;
    c.drone_size = 1.0;
    c.danger_distance = 10.0;
    c.turn_weight = 1.0;
    c.climb_weight = 1.0;
    c.turn_threshold = 45.0;
    c.climb_threshold = 45.0;
    c.ground_clearance = 0.0;
    return c;
}

std::shared_ptr<const Terrain> load_scenario_terrain(const Scenario& s, CostMode mode) {
    const Where where{s.file.string(), "terrain"};
    try {
        switch (s.terrain.kind) {
            case TerrainKind::dem:
                return load_dem(s.terrain.dem,
                                {mode == CostMode::reference ? DemGrid::reference : DemGrid::metric,
                                 s.terrain.nodata_height, s.terrain.band});
            case TerrainKind::synthetic:
                return synthetic_terrain(s.terrain.synthetic);
            case TerrainKind::flat:
                return flat_terrain(s.terrain.flat);
        }
    } catch (const ConfigError&) {
        throw;
    } catch (const Error& e) {
        throw ConfigError(s.terrain.kind == TerrainKind::dem ? where.child("file") : where,
                          e.what());
    }
    throw ConfigError(where, "unknown terrain kind");
}

std::shared_ptr<const PathModel> build_path_model(const Scenario& s, std::optional<CostMode> mode,
                                                  std::size_t nodes, const Registry* registry) {
    auto m = std::make_shared<PathModel>();
    m->mode = mode.value_or(s.mode);
    m->scenario_file = s.file;
    m->scenario_name = s.name;
    m->scenario_units = s.units;
    m->nodes = nodes == 0 ? s.nodes : nodes;
    if (m->nodes < 3)
        throw ConfigError({s.file.string(), "nodes"},
                          fmt::format("a path needs at least 3 nodes (start, one waypoint, goal), "
                                      "not {}",
                                      m->nodes));
    // Each evaluation walks every segment against every threat: sizes beyond these are a
    // mistake, and are refused before a decision vector or a threat list is sized from them.
    constexpr std::size_t max_nodes = 100000, max_threats = 100000;
    if (m->nodes > max_nodes)
        throw ConfigError({s.file.string(), "nodes"},
                          fmt::format("{} nodes is {} coordinates per path; a path has at most {} "
                                      "nodes",
                                      m->nodes, 3 * (m->nodes - 2), max_nodes));
    if (s.threats.size() > max_threats)
        throw ConfigError(
            {s.file.string(), "threats"},
            fmt::format("{} threats; a scenario has at most {}", s.threats.size(), max_threats));
    m->terrain = load_scenario_terrain(s, m->mode);
    const Terrain& t = *m->terrain;
    const UnitConversion convert(s, m->mode, t);

    set_map_limits(*m, t);
    GeographicInput geographic(t, m->mode, s.file.string());
    const auto place = [&](double x, double y, const std::optional<GeographicPoint>& given,
                           const std::string& key) {
        return given ? geographic.plane(*given, key) : convert.point(x, y);
    };
    const auto start_xy = place(s.start.x, s.start.y, s.start.geographic, "start");
    const auto goal_xy = place(s.goal.x, s.goal.y, s.goal.geographic, "goal");
    m->start = {start_xy[0], start_xy[1], s.start.height};
    m->goal = {goal_xy[0], goal_xy[1], s.goal.height};
    m->altitude_min = s.altitude_min;
    m->altitude_max = s.altitude_max;

    const CostSettings c = m->mode == CostMode::reference ? reference_cost_settings() : s.cost;
    apply_cost_settings(*m, c, convert);

    for (std::size_t i = 0; i < s.threats.size(); ++i) {
        const ThreatSpec& spec = s.threats[i];
        const std::string key = fmt::format("threats[{}]", i);
        m->threats.push_back(place_threat(spec, place(spec.x, spec.y, spec.geographic, key),
                                          convert.length(spec.radius), *m, {s.file.string(), key}));
    }

    check_endpoint(*m, m->start, {s.file.string(), "start"}, s.start.geographic);
    check_endpoint(*m, m->goal, {s.file.string(), "goal"}, s.goal.geographic);
    if (m->start == m->goal) throw ConfigError({s.file.string(), "goal"}, "the goal is the start");
    // Reference mode is the public code's frozen cost: it has no terms to add or weigh.
    if (m->mode == CostMode::safe) m->terms = resolve_cost_terms(*m, c.terms, c.weights, registry);
    return m;
}

}  // namespace starling::path_planning
