// The threat grid (threat_grid.hpp): it never misses a threat the linear scan keeps, and both
// cost modes give bit for bit the same answers through it as through the linear scan.

#include "path_planning_support.hpp"

#include "starling/core/random.hpp"
#include "starling/path_planning/cost/reference_cost.hpp"
#include "starling/path_planning/cost/safe_cost.hpp"
#include "starling/path_planning/cost/threat_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace starling;
using namespace starling::path_planning;

namespace {

// synthetic-1 for a mode, with `count` extra threats of random size (a third with a top, in
// safe mode), some placed on the straight start-goal line so that paths meet them.
std::shared_ptr<const PathModel> crowded_model(CostMode mode, std::size_t count, std::size_t nodes,
                                               std::uint64_t seed) {
    const auto base = build_path_model(
        load_scenario(testing::source_path("configs/scenarios/synthetic-1.yaml")), mode, nodes);
    auto m = std::make_shared<PathModel>(*base);
    m->drone_size *= 0.01;  // a small drone among many small threats
    Random random(seed);
    const double width = m->x_max - m->x_min, depth = m->y_max - m->y_min;
    for (std::size_t k = 0; k < count; ++k) {
        Threat t;
        if (k % 4 == 0) {
            const double along = random.uniform(0.2, 0.8);
            t.x = m->start[0] + along * (m->goal[0] - m->start[0]);
            t.y = m->start[1] + along * (m->goal[1] - m->start[1]);
        } else {
            t.x = m->x_min + random.uniform() * width;
            t.y = m->y_min + random.uniform() * depth;
        }
        // Smaller as they get more, so that some paths still pass between them.
        t.radius = random.uniform(0.002, 0.03) * width * (30.0 / double(count));
        if (mode == CostMode::safe && k % 3 == 0) {
            t.height = random.uniform(50.0, 400.0);
            t.top = *m->ground(t.x, t.y) + *t.height;
        }
        m->threats.push_back(t);
    }
    if (mode == CostMode::safe) m->terms = resolve_cost_terms(*m, {}, {});
    return m;
}

// The same model, its threats scanned one by one instead of through the grid.
std::shared_ptr<const PathModel> without_index(const PathModel& model) {
    auto m = std::make_shared<PathModel>(model);
    m->threat_index = false;
    if (m->mode == CostMode::safe) m->terms = resolve_cost_terms(*m, {}, {});
    return m;
}

// A random path: waypoints near the straight line (most), or anywhere on the map.
std::vector<double> random_path(const PathModel& m, Random& random) {
    std::vector<double> x(3 * m.waypoints());
    const bool anywhere = random.uniform() < 0.3;
    for (std::size_t k = 0; k < m.waypoints(); ++k) {
        const double along = double(k + 1) / double(m.waypoints() + 1);
        const double cx = m.start[0] + along * (m.goal[0] - m.start[0]);
        const double cy = m.start[1] + along * (m.goal[1] - m.start[1]);
        const double spread = 0.08 * (m.x_max - m.x_min);
        x[3 * k] = std::clamp(
            anywhere ? random.uniform(m.x_min, m.x_max) : cx + random.uniform(-spread, spread),
            m.x_min, m.x_max);
        x[3 * k + 1] = std::clamp(
            anywhere ? random.uniform(m.y_min, m.y_max) : cy + random.uniform(-spread, spread),
            m.y_min, m.y_max);
        x[3 * k + 2] = random.uniform(m.altitude_min - 20.0, m.altitude_max + 20.0);
    }
    return x;
}

bool same_bits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

template <class Cost>
void compare_grid_with_linear_scan(CostMode mode) {
    // 12 nodes: the grid's segment masks; 80 (more than 64 segments): its sorted pairs.
    for (const auto& [count, nodes] : std::vector<std::pair<std::size_t, std::size_t>>{
             {30, 12}, {300, 12}, {2000, 12}, {300, 80}}) {
        const auto model = crowded_model(mode, count, nodes, 7 + count);
        const Cost indexed(model), linear(without_index(*model));
        Random random(count);
        std::size_t mismatches = 0, collisions = 0, in_band = 0, feasible = 0;
        for (int i = 0; i < 400; ++i) {
            const std::vector<double> x = random_path(*model, random);
            CostBreakdown a, b;
            indexed.evaluate(x, a);
            linear.evaluate(x, b);
            const double fa = a.total, fb = b.total;
            const bool same =
                same_bits(fa, fb) && same_bits(a.total, b.total) &&
                same_bits(a.violation, b.violation) &&
                same_bits(a.relaxed_total, b.relaxed_total) && a.feasible == b.feasible &&
                std::equal(a.terms.begin(), a.terms.end(), b.terms.begin(), same_bits) &&
                same_bits(indexed.evaluate(x), linear.evaluate(x));
            mismatches += !same;
            collisions += b.terms[1] == std::numeric_limits<double>::infinity();
            in_band += b.terms[1] > 0.0 && b.terms[1] < std::numeric_limits<double>::infinity();
            feasible += b.feasible;
        }
        INFO(to_string(mode) << " mode, " << count << " threats, " << nodes
                             << " nodes: " << collisions << " paths collide, " << in_band
                             << " in a danger band, " << feasible << " feasible");
        CHECK(mismatches == 0);
        // The comparison means something only if the paths meet the threats both ways (long
        // paths all collide somewhere; their relaxed totals still sum every band pair).
        CHECK(collisions > 0);
        if (nodes == 12) CHECK(in_band > 0);
    }
}

}  // namespace

TEST_CASE("the threat grid lists every threat whose reach box meets a query box",
          "[path_planning][threat_grid]") {
    Random random(3);
    for (const std::size_t n : {24u, 100u, 1000u}) {
        std::vector<double> x(n), y(n), reach(n);
        for (std::size_t t = 0; t < n; ++t) {
            x[t] = random.uniform(-500.0, 4500.0);
            y[t] = random.uniform(0.0, 3000.0);
            reach[t] = random.uniform(0.0, 150.0);
        }
        const detail::ThreatGrid grid(x, y, reach);
        REQUIRE_FALSE(grid.empty());
        std::vector<std::uint32_t> found;
        std::size_t missed = 0, kept = 0;
        for (int q = 0; q < 2000; ++q) {
            const double ax = random.uniform(-1000.0, 5000.0), bx = random.uniform(-1000.0, 5000.0);
            const double ay = random.uniform(-500.0, 3500.0);
            const double by = ay + random.uniform(-400.0, 400.0);
            const double x0 = std::min(ax, bx), x1 = std::max(ax, bx);
            const double y0 = std::min(ay, by), y1 = std::max(ay, by);
            found.clear();
            grid.query(x0, x1, y0, y1, found);
            std::sort(found.begin(), found.end());
            for (std::size_t t = 0; t < n; ++t) {
                // The cost modes' rejection test.
                const double gap =
                    std::max(std::max(x0 - x[t], x[t] - x1), std::max(y0 - y[t], y[t] - y1));
                if (gap > reach[t]) continue;
                ++kept;
                missed += !std::binary_search(found.begin(), found.end(), std::uint32_t(t));
            }
        }
        INFO(n << " threats, " << kept << " pairs kept by the linear test");
        CHECK(kept > 0);
        CHECK(missed == 0);
    }
    // Few threats: no grid, the costs scan them all.
    CHECK(detail::ThreatGrid(std::vector<double>(5, 0.0), std::vector<double>(5, 0.0),
                             std::vector<double>(5, 1.0))
              .empty());
}

TEST_CASE("the reference cost gives the same bits through the threat grid as without it",
          "[path_planning][threat_grid][reference]") {
    compare_grid_with_linear_scan<ReferenceCost>(CostMode::reference);
}

TEST_CASE("the safe cost gives the same bits through the threat grid as without it",
          "[path_planning][threat_grid][safe]") {
    compare_grid_with_linear_scan<SafeCost>(CostMode::safe);
}
