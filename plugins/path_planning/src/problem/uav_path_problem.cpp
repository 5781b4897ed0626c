#include "starling/path_planning/problem/uav_path_problem.hpp"

#include "starling/core/error.hpp"
#include "starling/experiment/results.hpp"
#include "starling/path_planning/cost/reference_cost.hpp"
#include "starling/path_planning/cost/safe_cost.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace starling::path_planning {

namespace {

using results::number_or_null;

// Indices 0, stride, 2 stride, ... so that at most `limit` are taken.
std::vector<std::size_t> sample_indices(std::size_t count, std::size_t limit) {
    const std::size_t stride = (count + limit - 1) / limit;
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < count; i += stride)
        out.push_back(i);
    return out;
}

}  // namespace

UavPathProblem::UavPathProblem(std::shared_ptr<const PathModel> model, double corridor)
    : model_(std::move(model)), corridor_(corridor) {
    if (!(corridor_ >= 0.0) || !std::isfinite(corridor_))
        throw Error(
            fmt::format("uav-path: corridor must be a finite number >= 0, got {}", corridor_));
    const PathModel& m = *model_;
    const auto d = Eigen::Index(3 * m.waypoints());
    Vector lo(d), hi(d);
    for (Eigen::Index i = 0; i < d; i += 3) {
        lo[i] = m.x_min;
        hi[i] = m.x_max;
        lo[i + 1] = m.y_min;
        hi[i + 1] = m.y_max;
        lo[i + 2] = m.altitude_min;
        hi[i + 2] = m.altitude_max;
    }
    bounds_ = Bounds(lo, hi);
    if (m.mode == CostMode::reference)
        cost_ = std::make_unique<ReferenceCost>(model_);
    else
        cost_ = std::make_unique<SafeCost>(model_);
}

UavPathProblem::UavPathProblem(const UavPathProblem& other)
    : model_(other.model_),
      bounds_(other.bounds_),
      corridor_(other.corridor_),
      cost_(other.cost_->clone()) {}

CostBreakdown UavPathProblem::breakdown(std::span<const double> x) const {
    CostBreakdown b;
    cost_->evaluate(x, b);
    return b;
}

void UavPathProblem::sample_initial(std::span<double> x, Random& rng) const {
    const PathModel& m = *model_;
    const std::size_t waypoints = m.waypoints();
    if (x.size() != 3 * waypoints) throw Error("uav-path: decision vector of the wrong size");
    const double dx = m.goal[0] - m.start[0], dy = m.goal[1] - m.start[1];
    const double reach = corridor_ * std::sqrt(dx * dx + dy * dy);
    for (std::size_t k = 0; k < waypoints; ++k) {
        const double t = double(k + 1) / double(waypoints + 1);
        const double ox = rng.uniform(-reach, reach), oy = rng.uniform(-reach, reach);
        x[3 * k] = std::clamp(m.start[0] + t * dx + ox, m.x_min, m.x_max);
        x[3 * k + 1] = std::clamp(m.start[1] + t * dy + oy, m.y_min, m.y_max);
        x[3 * k + 2] = rng.uniform(m.altitude_min, m.altitude_max);
    }
}

Evaluation UavPathProblem::terms(std::span<const double> x) const {
    const CostBreakdown b = breakdown(x);
    Evaluation e;
    e.fitness = b.total;
    e.feasible = b.feasible;
    e.violation = b.violation;
    const std::vector<TermName>& names = cost_->terms();
    e.terms.reserve(names.size());
    for (std::size_t i = 0; i < names.size(); ++i)
        e.terms.push_back({names[i].key, b.terms[i]});
    return e;
}

std::optional<ChainAnchor> UavPathProblem::anchor() const {
    const PathModel& m = *model_;
    ChainAnchor a;
    a.origin = Vector{{m.start[0], m.start[1], m.start[2]}};
    a.target = Vector{{m.goal[0], m.goal[1], m.goal[2]}};
    a.point_dimension = 3;
    a.azimuth_convention = m.mode == CostMode::reference ? "reference" : "standard";
    return a;
}

std::vector<PathPoint> UavPathProblem::path(std::span<const double> x) const {
    const PathModel& m = *model_;
    if (x.size() != dimension()) throw Error("uav-path: decision vector of the wrong size");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto point = [&](double px, double py, double agl) {
        return PathPoint{px, py, agl, m.altitude(px, py, agl).value_or(nan)};
    };
    std::vector<PathPoint> out;
    out.push_back(point(m.start[0], m.start[1], m.start[2]));
    for (std::size_t i = 0; i < x.size(); i += 3)
        out.push_back(point(x[i], x[i + 1], x[i + 2]));
    out.push_back(point(m.goal[0], m.goal[1], m.goal[2]));
    return out;
}

nlohmann::json UavPathProblem::describe_solution(std::span<const double> x) const {
    nlohmann::json points = nlohmann::json::array();
    for (const PathPoint& p : path(x))
        points.push_back(
            {{"x", p.x}, {"y", p.y}, {"agl", p.agl}, {"amsl", number_or_null(p.amsl)}});
    return {{"path", points}};
}

nlohmann::json terrain_preview(const PathModel& m, std::size_t limit) {
    const Terrain& t = *m.terrain;
    const auto columns = sample_indices(t.columns(), limit);
    const auto rows = sample_indices(t.rows(), limit);
    const bool pixels = m.mode == CostMode::reference;
    nlohmann::json xs = nlohmann::json::array(), ys = nlohmann::json::array(),
                   heights = nlohmann::json::array();
    for (std::size_t c : columns)
        xs.push_back(pixels ? double(c + 1) : double(c) * t.spacing_x());
    // Rows in increasing y: north to south in pixels, south to north in metres.
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const std::size_t r = pixels ? rows[k] : t.rows() - 1 - rows[k];
        ys.push_back(pixels ? double(r + 1) : double(t.rows() - 1 - r) * t.spacing_y());
        nlohmann::json line = nlohmann::json::array();
        for (std::size_t c : columns)
            line.push_back(double(t.pixel(c, r)));
        heights.push_back(std::move(line));
    }
    return {{"x", xs}, {"y", ys}, {"height", heights}};
}

nlohmann::json UavPathProblem::metadata() const {
    const PathModel& m = *model_;
    nlohmann::json threats = nlohmann::json::array();
    for (const Threat& t : m.threats)
        threats.push_back({{"x", t.x},
                           {"y", t.y},
                           {"radius", t.radius},
                           {"top", t.top ? nlohmann::json(*t.top) : nlohmann::json(nullptr)}});
    const Terrain& terrain = *m.terrain;
    return {
        {"kind", "uav-path"},
        {"scenario", m.scenario_file.string()},
        {"dem", terrain.origin().kind == TerrainKind::dem
                    ? nlohmann::json(terrain.origin().file.string())
                    : nlohmann::json(nullptr)},
        {"mode", to_string(m.mode)},
        {"units", {{"xy", m.xy_unit()}, {"z", "m"}}},
        {"start", {m.start[0], m.start[1], m.start[2]}},
        {"goal", {m.goal[0], m.goal[1], m.goal[2]}},
        {"altitude", {{"min", m.altitude_min}, {"max", m.altitude_max}}},
        {"threats", threats},
        {"danger_distance", m.danger_distance},
        {"drone_size", m.drone_size},
        {"terrain", terrain_preview(m)},
    };
}

UavPathProblem make_uav_path_problem(const std::filesystem::path& scenario_file,
                                     std::optional<CostMode> mode, std::size_t nodes,
                                     double corridor, const Registry* registry) {
    return UavPathProblem(build_path_model(load_scenario(scenario_file), mode, nodes, registry),
                          corridor);
}

}  // namespace starling::path_planning
