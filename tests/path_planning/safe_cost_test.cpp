// The safe cost on hand-built cases whose answers are known: a ridge between two waypoints, a
// pass through the danger zone at a known distance, the altitude band, smoothness.

#include "path_planning_support.hpp"

#include "starling/core/random.hpp"
#include "starling/core/vector_math.hpp"
#include "starling/path_planning/cost/angles.hpp"
#include "starling/path_planning/cost/paper_terms.hpp"
#include "starling/path_planning/problem/uav_path_problem.hpp"

#include <array>
#include <cmath>
#include <limits>

using namespace starling;
using namespace starling::path_planning;

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// A 1000 m x 1000 m map of 10 m pixels, flat at 0 m, with an optional north-south ridge at
// x = 500 m (pixel column 50) of the given height.
std::shared_ptr<const Terrain> test_terrain(double ridge_height) {
    const std::size_t n = 101;
    std::vector<float> heights(n * n, 0.0f);
    for (std::size_t r = 0; r < n; ++r)
        for (std::size_t c = 49; c <= 51; ++c)
            heights[r * n + c] = float(ridge_height);
    TerrainOrigin origin;
    origin.description = "test terrain";
    return std::make_shared<const Terrain>(n, n, std::move(heights), 10.0, 10.0, true,
                                           Georeference{}, origin);
}

// A safe-mode model with `nodes` points from (100, 500) to (900, 500), 150 m above ground.
std::shared_ptr<PathModel> test_model(std::size_t nodes, double ridge_height = 0.0) {
    auto m = std::make_shared<PathModel>();
    m->mode = CostMode::safe;
    m->terrain = test_terrain(ridge_height);
    m->scenario_name = "hand-built";
    m->nodes = nodes;
    m->start = {100.0, 500.0, 150.0};
    m->goal = {900.0, 500.0, 150.0};
    m->x_min = 0.0;
    m->x_max = 1000.0;
    m->y_min = 0.0;
    m->y_max = 1000.0;
    m->altitude_min = 100.0;
    m->altitude_max = 200.0;
    m->drone_size = 1.0;
    m->danger_distance = 10.0;
    m->turn_threshold = 0.0;
    m->climb_threshold = 0.0;
    m->ground_clearance = 1.0;
    return m;
}

// The model with its cost terms built from its settings as they are now (build_path_model does
// this for a scenario): the tests change a model's settings between evaluations.
std::shared_ptr<const PathModel> resolved(std::shared_ptr<PathModel> m) {
    m->terms = resolve_cost_terms(*m, {}, {});
    return m;
}

CostBreakdown cost_of(const std::shared_ptr<PathModel>& model, std::vector<double> x) {
    const UavPathProblem problem(resolved(model));
    const CostBreakdown b = problem.breakdown(x);
    CHECK(problem.evaluate(x) == b.total);  // the fast path agrees
    return b;
}

}  // namespace

TEST_CASE("a segment between two high waypoints that clips a ridge is infeasible",
          "[path_planning][safe]") {
    // Waypoints 200 m above flat ground on either side of the ridge; the straight segment
    // between them is at 200 m altitude where the ridge stands 300 m high.
    const std::vector<double> over_the_ridge{400.0, 500.0, 200.0, 600.0, 500.0, 200.0};
    const CostBreakdown clipped = cost_of(test_model(4, 300.0), over_the_ridge);
    CHECK_FALSE(clipped.feasible);
    CHECK(clipped.terms[2] == infinity);  // F3: terrain clearance along the segment
    CHECK(clipped.total == infinity);
    CHECK(std::isfinite(clipped.terms[0]));  // the other terms are still reported

    // The same path over a 150 m ridge clears it by 50 m.
    const CostBreakdown cleared = cost_of(test_model(4, 150.0), over_the_ridge);
    CHECK(cleared.feasible);
    CHECK(cleared.terms[2] == Approx(2 * 50.0));  // |200 - 150| at both waypoints
    // Reference mode, which only looks at the path's points, would not see this ridge: the
    // waypoints themselves are over flat ground, so the check must be along the segment.
}

TEST_CASE("a segment in the danger zone at distance d costs S + D + R - d",
          "[path_planning][safe]") {
    // One waypoint, on the straight line start-goal (y = 500); a threat of radius 20 centred
    // 25 m off that line, above the middle of the second segment.
    auto m = test_model(3);
    m->threats.push_back({700.0, 525.0, 20.0, std::nullopt, std::nullopt});
    const std::vector<double> x{500.0, 500.0, 150.0};
    const CostBreakdown b = cost_of(m, x);
    CHECK(b.feasible);
    // S + D + R - d = 10 + 1 + 20 - 25.
    CHECK(b.terms[1] == Approx(6.0).margin(1e-12));
    CHECK(b.terms[0] == Approx(800.0));
    CHECK(b.terms[3] == Approx(0.0).margin(1e-12));  // straight and level: no turn, no climb
    CHECK(b.total == Approx(5 * 800.0 + 6.0 + 10 * 0.0));

    SECTION("closer than R + D is a collision") {
        m->threats[0].y = 520.5;
        CHECK(cost_of(m, x).terms[1] == infinity);
    }
    SECTION("farther than S + D + R costs nothing") {
        m->threats[0].y = 531.5;
        CHECK(cost_of(m, x).terms[1] == 0.0);
    }
    SECTION("a threat whose top is below the path by more than S + D costs nothing") {
        m->threats[0].y = 500.0;  // right under the path
        m->threats[0].height = 100.0;
        m->threats[0].top = 100.0;  // flat ground at 0 m; the path flies at 150 m
        CHECK(cost_of(m, x).terms[1] == 0.0);
    }
    SECTION("passing over a top within the danger distance costs by the vertical clearance") {
        m->threats[0].y = 500.0;
        m->threats[0].top = 145.0;  // 5 m under the path: clearance c = 5, cost S + D - c
        CHECK(cost_of(m, x).terms[1] == Approx(6.0).margin(1e-6));
    }
}

TEST_CASE("waypoints outside [h_min, h_max] are infeasible", "[path_planning][safe]") {
    auto m = test_model(3);
    CHECK(cost_of(m, {500.0, 500.0, 200.0}).feasible);
    const CostBreakdown high = cost_of(m, {500.0, 500.0, 200.5});
    CHECK_FALSE(high.feasible);
    CHECK(high.terms[2] == infinity);
    CHECK_FALSE(cost_of(m, {500.0, 500.0, 99.0}).feasible);
    CHECK_FALSE(cost_of(m, {1000.5, 500.0, 150.0}).feasible);  // off the map
}

TEST_CASE("smoothness adds turning angles and changes of climb angle, in degrees",
          "[path_planning][safe]") {
    auto m = test_model(3);
    m->goal = {500.0, 900.0, 150.0};
    // Start (100, 500) -> (500, 500) -> goal (500, 900): a 90 degree turn, level.
    const CostBreakdown turn = cost_of(m, {500.0, 500.0, 150.0});
    CHECK(turn.terms[3] == Approx(90.0));
    m->turn_threshold = 90.0;  // angles at or below the threshold are free
    CHECK(cost_of(m, {500.0, 500.0, 150.0}).terms[3] == Approx(0.0).margin(1e-12));
    // Climb 50 m over 400 m then descend 50 m over 400 m (straight line in plan view).
    m->goal = {900.0, 500.0, 150.0};
    m->turn_threshold = 0.0;
    const double climb = std::atan2(50.0, 400.0) * 180.0 / M_PI;
    CHECK(cost_of(m, {500.0, 500.0, 200.0}).terms[3] == Approx(2 * climb));
    m->climb_weight = 0.5;
    CHECK(cost_of(m, {500.0, 500.0, 200.0}).terms[3] == Approx(climb));
}

TEST_CASE("the angle threshold test agrees with the arc tangent wherever it decides",
          "[path_planning][safe][reference]") {
    // angles.hpp's AngleThreshold: both cost modes' smoothness terms skip the arc tangent of
    // the angles it finds clearly under their threshold (45 degrees in reference mode).
    constexpr double degrees = 180.0 / 3.14159265358979323846;
    Random random(45);
    for (const double threshold : {45.0, 30.0, 90.0, 135.0, 1.0, 179.0}) {
        INFO("threshold " << threshold);
        const AngleThreshold test(threshold);
        std::size_t decided = 0, close_calls = 0;
        for (int trial = 0; trial < 20000; ++trial) {
            // Random angles, and angles within 1e-15 .. 1e-6 radians of the threshold; lengths
            // from 1e-6 to 1e6.
            const double near = std::pow(10.0, random.uniform(-15.0, -6.0));
            const double phi = trial % 2 ? random.uniform(0.0, 3.14159265358979323846)
                                         : threshold / degrees + (trial % 4 ? near : -near);
            const double theta = random.uniform(-3.0, 3.0);
            const double la = std::pow(10.0, random.uniform(-6.0, 6.0));
            const double lb = std::pow(10.0, random.uniform(-6.0, 6.0));
            const double ax = la * std::cos(theta), ay = la * std::sin(theta);
            const double bx = lb * std::cos(theta + phi), by = lb * std::sin(theta + phi);
            const double cross = std::abs(ax * by - ay * bx), dot = ax * bx + ay * by;
            const bool exact = atan2d(cross, dot) > threshold;
            const AngleVerdict verdict = test.compare(cross, dot);
            if (verdict == AngleVerdict::close_call) {
                ++close_calls;
                continue;
            }
            ++decided;
            REQUIRE((verdict == AngleVerdict::above) == exact);
        }
        CHECK(decided > 10000);  // every random angle, and the near ones farther than 1e-10
        CHECK(close_calls > 1000);
    }
    // A change of climb is the angle between the segments' (length, rise) directions.
    const AngleThreshold forty_five(45.0);
    CHECK(compare_climbs(forty_five, 1.0, 0.0, 1.0, 2.0) == AngleVerdict::above);   // 0 to 63.4
    CHECK(compare_climbs(forty_five, 1.0, 0.5, 1.0, -0.2) == AngleVerdict::below);  // 26.6 to -11.3
    CHECK(compare_climbs(forty_five, 0.0, 0.0, 1.0, 0.5) ==
          AngleVerdict::below);  // (0, 0) is (1, 0)
    // Outside (0, 180) degrees, and for NaN, every angle goes to the arc tangent.
    CHECK(AngleThreshold(180.0).compare(1.0, -1.0) == AngleVerdict::close_call);
    CHECK(AngleThreshold(0.0).compare(1.0, 0.0) == AngleVerdict::close_call);
    CHECK(forty_five.compare(std::nan(""), 1.0) == AngleVerdict::close_call);
}

TEST_CASE("the cylinder clearance is the distance to the solid cylinder", "[path_planning][safe]") {
    const double a[3] = {-100.0, 0.0, 150.0}, b[3] = {100.0, 0.0, 150.0};
    // Unbounded cylinder of radius 10 centred 30 m off the segment: 20 m.
    CHECK(ThreatTerm::cylinder_clearance(a, b, 0.0, 30.0, 10.0, infinity) == Approx(20.0));
    // Top at 140 m, right under the segment: 10 m above it.
    CHECK(ThreatTerm::cylinder_clearance(a, b, 0.0, 0.0, 10.0, 140.0) == Approx(10.0));
    // Top at 146 m and 13 m off to the side: the edge of the top is (3, 4) away.
    CHECK(ThreatTerm::cylinder_clearance(a, b, 0.0, 13.0, 10.0, 146.0) == Approx(5.0));
}

// The threat term's value for threats with tops, written from its definition: every segment
// that rises above a threat's top measured by the search over the segment, with no shortcut.
double threat_term_by_definition(const PathModel& m, const std::vector<double>& x) {
    std::vector<std::array<double, 3>> points{{m.start[0], m.start[1], m.start[2]}};
    for (std::size_t k = 0; k < m.waypoints(); ++k)
        points.push_back({x[3 * k], x[3 * k + 1], x[3 * k + 2]});
    points.push_back({m.goal[0], m.goal[1], m.goal[2]});
    double band = 0.0;
    bool collided = false;
    for (const Threat& t : m.threats) {
        const double collision = t.radius + m.drone_size, outer = collision + m.danger_distance;
        for (std::size_t s = 0; s + 1 < points.size(); ++s) {
            const double* a = points[s].data();
            const double* b = points[s + 1].data();
            const double top = std::max(a[2], b[2]) > *t.top ? *t.top : infinity;
            const double d =
                t.radius + ThreatTerm::cylinder_clearance(a, b, t.x, t.y, t.radius, top);
            if (d > outer) continue;
            if (d <= collision)
                collided = true;
            else
                band += outer - d;
        }
    }
    return collided ? infinity : band;
}

TEST_CASE("threats with tops: segments far from one horizontally skip the search, nothing else",
          "[path_planning][safe]") {
    // Forty masts of 10-40 m radius and tops 120-180 m above the flat ground, paths at 100-200 m:
    // segments pass beside them, over them and through them.
    auto m = test_model(6);
    m->danger_distance = 30.0;
    Random random(11);
    for (int k = 0; k < 40; ++k) {
        Threat t;
        t.x = random.uniform(100.0, 900.0);
        t.y = random.uniform(100.0, 900.0);
        t.radius = random.uniform(10.0, 40.0);
        t.height = random.uniform(120.0, 180.0);
        t.top = *t.height;
        m->threats.push_back(t);
    }
    const UavPathProblem problem(resolved(m));
    std::size_t in_band = 0, collisions = 0;
    for (int i = 0; i < 300; ++i) {
        std::vector<double> x(3 * m->waypoints());
        for (std::size_t k = 0; k < m->waypoints(); ++k) {
            x[3 * k] = random.uniform(50.0, 950.0);
            x[3 * k + 1] = random.uniform(50.0, 950.0);
            x[3 * k + 2] = random.uniform(100.0, 200.0);
        }
        const double term = problem.breakdown(x).terms[1];
        const double expected = threat_term_by_definition(*m, x);
        INFO("path " << i);
        if (expected == infinity)
            CHECK(term == infinity);
        else
            CHECK(term == Approx(expected).epsilon(1e-9).margin(1e-9));
        collisions += expected == infinity;
        in_band += expected > 0.0 && expected < infinity;
    }
    // The comparison means something only if paths meet the masts both ways.
    CHECK(collisions > 0);
    CHECK(in_band > 0);
}

TEST_CASE("the fast ground-clearance check agrees with sampling every point",
          "[path_planning][safe]") {
    // Rugged synthetic terrain flown low: many segments come close to the ground.
    SyntheticTerrainOptions o;
    o.width = 3000;
    o.depth = 3000;
    o.resolution = 10;
    o.relief = 300;
    o.seed = 5;
    auto m = std::make_shared<PathModel>(*test_model(6));
    m->terrain = synthetic_terrain(o);
    m->x_max = m->y_max = 3000.0;
    m->altitude_min = 10.0;
    m->altitude_max = 120.0;
    m->ground_clearance = 8.0;
    m->start = {100.0, 100.0, 60.0};
    m->goal = {2900.0, 2900.0, 60.0};
    const UavPathProblem problem(resolved(m));
    const Terrain& t = *m->terrain;
    Random random(17);
    std::size_t infeasible = 0, feasible = 0;
    for (int trial = 0; trial < 400; ++trial) {
        std::vector<double> x(12);
        for (std::size_t k = 0; k < 4; ++k) {
            x[3 * k] = random.uniform(0.0, 3000.0);
            x[3 * k + 1] = random.uniform(0.0, 3000.0);
            x[3 * k + 2] = random.uniform(60.0, 120.0);
        }
        // Sampling every point as the documentation describes it.
        std::vector<std::array<double, 3>> p{{m->start[0], m->start[1], 0.0}};
        for (std::size_t k = 0; k < 4; ++k)
            p.push_back({x[3 * k], x[3 * k + 1], x[3 * k + 2]});
        p.push_back({m->goal[0], m->goal[1], m->goal[2]});
        p[0][2] = m->start[2];
        bool clear = true;
        for (std::size_t s = 0; s + 1 < p.size(); ++s) {
            const double za = p[s][2] + t.height_at(p[s][0], p[s][1]);
            const double zb = p[s + 1][2] + t.height_at(p[s + 1][0], p[s + 1][1]);
            const double length = std::hypot(p[s + 1][0] - p[s][0], p[s + 1][1] - p[s][1]);
            const double samples = std::ceil(length / 10.0);
            for (double k = 1; k < samples; ++k) {
                const double f = k / samples;
                const double ground = t.height_at(p[s][0] + f * (p[s + 1][0] - p[s][0]),
                                                  p[s][1] + f * (p[s + 1][1] - p[s][1]));
                if (za + f * (zb - za) - ground < m->ground_clearance) clear = false;
            }
        }
        const CostBreakdown b = problem.breakdown(x);
        CHECK((b.terms[2] < infinity) == clear);
        (clear ? feasible : infeasible) += 1;
    }
    // Both outcomes occur, so the comparison means something.
    CHECK(feasible > 20);
    CHECK(infeasible > 20);
}

TEST_CASE("safe mode measures how far a path is from feasible", "[safe][constraints]") {
    // One waypoint at (500, 500): the path is the straight line from (100, 500) to (900, 500).
    SECTION("a threat the line passes through: the depth into its collision zone") {
        auto m = test_model(3);
        m->threats = {{500.0, 530.0, 50.0, std::nullopt}};  // collision zone R + D = 51
        const UavPathProblem problem(resolved(m));
        const std::vector<double> x{500.0, 500.0, 150.0};
        const ConstrainedCost c = problem.evaluate_constrained(x);
        // Both segments end at (500, 500), 30 m from the centre: 21 m deep, twice.
        CHECK(c.violation == Approx(2 * 21.0));
        CHECK(std::isfinite(c.cost));
        CHECK(std::isinf(problem.evaluate(x)));
        // Moving the threat away shrinks the violation: "less infeasible" is closer to flyable.
        m->threats = {{500.0, 545.0, 50.0, std::nullopt}};
        CHECK(UavPathProblem(resolved(m)).evaluate_constrained(x).violation == Approx(2 * 6.0));
    }
    SECTION("a waypoint above the band: its height beyond h_max") {
        const UavPathProblem problem(resolved(test_model(3)));
        const ConstrainedCost c = problem.evaluate_constrained(std::vector<double>{500, 500, 230});
        CHECK(c.violation == Approx(30.0));
        CHECK(c.cost > 0.0);
    }
    SECTION("a segment into a ridge: the worst shortfall below the ground clearance") {
        // The ridge is 400 m high; the waypoints fly 150 m above flat ground, so the segments
        // cross it 250 m too low, plus the 1 m clearance.
        const UavPathProblem problem(resolved(test_model(3, 400.0)));
        const ConstrainedCost c = problem.evaluate_constrained(std::vector<double>{300, 500, 150});
        CHECK(c.violation == Approx(251.0).margin(1e-6));
    }
    SECTION("a feasible path: no violation and the cost of evaluate()") {
        const UavPathProblem problem(resolved(test_model(3)));
        const std::vector<double> x{500.0, 500.0, 150.0};
        const ConstrainedCost c = problem.evaluate_constrained(x);
        CHECK(c.violation == 0.0);
        CHECK(c.cost == problem.evaluate(x));
    }
}

TEST_CASE("the problem's initial paths lie near the straight line, inside the band",
          "[constraints][initialization]") {
    const UavPathProblem problem(resolved(test_model(12)), 0.05);  // 5 % of 800 m: 40 m
    Random rng(11);
    std::vector<double> x(3 * 10);
    for (int trial = 0; trial < 20; ++trial) {
        problem.sample_initial(x, rng);
        for (std::size_t k = 0; k < 10; ++k) {
            const double along = 100.0 + 800.0 * double(k + 1) / 11.0;
            CHECK(std::abs(x[3 * k] - along) <= 40.0);
            CHECK(std::abs(x[3 * k + 1] - 500.0) <= 40.0);
            CHECK(x[3 * k + 2] >= 100.0);
            CHECK(x[3 * k + 2] <= 200.0);
        }
    }
    CHECK_THROWS_WITH(UavPathProblem(resolved(test_model(3)), -1.0), Catch::Contains("corridor"));
}
