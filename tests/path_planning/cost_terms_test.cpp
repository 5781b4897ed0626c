// Cost terms as components (path_cost_term.hpp): the safe cost is the weighted sum of a list of
// terms read by name; weights by name and the paper's list agree bit for bit; a term added
// through a registry (as a plugin adds one) is evaluated, weighted, named in results and can
// make a path infeasible with its own violation; a scenario's mistakes are named.

#include "path_planning_support.hpp"

#include "starling/core/error.hpp"
#include "starling/core/random.hpp"
#include "starling/core/registry.hpp"
#include "starling/path_planning/cost/path_cost_term.hpp"
#include "starling/path_planning/problem/uav_path_problem.hpp"
#include "starling/path_planning/terrain/geographic_frame.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <functional>
#include <limits>

using namespace starling;
using namespace starling::path_planning;

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

// Flat ground, one threat near the straight line; `cost` is the scenario's cost section.
std::string scenario_text(const std::string& cost) {
    return fmt::format(
        "mode: safe\n"
        "terrain: {{type: synthetic, seed: 3, width: 2000, depth: 2000, resolution: 10, "
        "relief: 200}}\n"
        "start: [100, 100, 150]\ngoal: [1900, 1900, 150]\nnodes: 6\n"
        "altitude: {{min: 100, max: 200}}\n"
        "threats: [{{x: 1000, y: 1000, radius: 150}}]\n{}",
        cost);
}

// A term that does not exist in starling: the metres climbed, a hard limit on them when
// `limit` > 0 (the violation: the excess).
class ClimbTerm final : public CopyablePathCostTerm<ClimbTerm> {
  public:
    explicit ClimbTerm(double limit) : limit_(limit) {}
    bool hard() const override { return limit_ > 0.0; }
    TermValue evaluate(const PathGeometry& path, bool, double& violation) const override {
        double climbed = 0.0;
        for (std::size_t s = 0; s < path.segments(); ++s)
            climbed += std::max(path.z[s + 1] - path.z[s], 0.0);
        if (limit_ > 0.0 && climbed > limit_) {
            violation += climbed - limit_;
            return {infinity, climbed};
        }
        return {climbed, climbed};
    }

  private:
    double limit_;
};

Registry registry_with_climb() {
    Registry r;
    register_cost_terms(r);
    r.set_origin("test plugin");
    add_cost_term(r, {{"climb",
                       "metres climbed",
                       {real_parameter("limit", 0.0, 0.0, {}, "metres allowed; 0: no limit")}},
                      "",
                      3.0,
                      [](const CostTermContext& c) {
                          return std::make_unique<ClimbTerm>(c.parameters.real("limit"));
                      }});
    return r;
}

// The built-in terms and one more without parameters, added as a plugin adds one.
Registry registry_with_term(
    const std::string& name, const std::string& summary,
    std::function<std::unique_ptr<PathCostTerm>(const CostTermContext&)> factory) {
    Registry r;
    register_cost_terms(r);
    add_cost_term(r, {{name, summary, {}}, "", 1.0, std::move(factory)});
    return r;
}

std::vector<std::vector<double>> random_paths(const UavPathProblem& p, std::size_t count) {
    Random random(11);
    std::vector<std::vector<double>> out;
    for (std::size_t i = 0; i < count; ++i) {
        std::vector<double> x(p.dimension());
        p.sample_initial(x, random);
        for (std::size_t k = 2; k < x.size(); k += 3)  // some outside the height band
            x[k] += random.uniform(-20.0, 20.0);
        out.push_back(x);
    }
    return out;
}

bool same_bits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

std::string error_of(const std::filesystem::path& file, const Registry* registry = nullptr) {
    try {
        make_uav_path_problem(file, std::nullopt, 0, UavPathProblem::default_corridor, registry);
    } catch (const ConfigError& e) {
        return e.what();
    }
    FAIL("no error for " << file.string());
    return "";
}

}  // namespace

TEST_CASE("the safe cost's terms are the paper's four, named from one list",
          "[path_planning][cost_terms]") {
    testing::TemporaryFolder folder;
    const UavPathProblem p = make_uav_path_problem(folder.write("s.yaml", scenario_text("")));
    const auto& names = p.cost().terms();
    REQUIRE(names.size() == 4);
    CHECK(names[0].key == "F1");
    CHECK(names[0].name == "length");
    CHECK(names[3].name == "smoothness");
    const auto x = random_paths(p, 1)[0];
    const Evaluation e = p.terms(x);
    REQUIRE(e.terms.size() == 4);
    for (std::size_t i = 0; i < 4; ++i)
        CHECK(e.terms[i].name == names[i].key);
}

TEST_CASE("weights by name, the paper's list and the defaults give the same bits",
          "[path_planning][cost_terms]") {
    testing::TemporaryFolder folder;
    const UavPathProblem by_default =
        make_uav_path_problem(folder.write("a.yaml", scenario_text("")));
    const UavPathProblem by_list = make_uav_path_problem(
        folder.write("b.yaml", scenario_text("cost: {weights: [5, 1, 10, 1]}\n")));
    const UavPathProblem by_name = make_uav_path_problem(folder.write(
        "c.yaml",
        scenario_text("cost: {weights: {smoothness: 1, altitude: 10, threats: 1, length: 5}}\n")));
    const UavPathProblem heavier = make_uav_path_problem(
        folder.write("d.yaml", scenario_text("cost: {weights: {length: 6}}\n")));
    std::size_t feasible = 0, compared = 0;
    for (const auto& x : random_paths(by_default, 200)) {
        const CostBreakdown a = by_default.breakdown(x);
        for (const UavPathProblem* other : {&by_list, &by_name}) {
            const CostBreakdown b = other->breakdown(x);
            CHECK(same_bits(a.total, b.total));
            CHECK(same_bits(a.relaxed_total, b.relaxed_total));
            CHECK(same_bits(a.violation, b.violation));
            CHECK(same_bits(other->evaluate(x), by_default.evaluate(x)));
        }
        if (a.feasible) {
            ++feasible;
            // 6 instead of 5 on the length: one more length.
            CHECK(heavier.evaluate(x) == Approx(a.total + a.terms[0]).epsilon(1e-12));
        }
        ++compared;
    }
    INFO(feasible << " of " << compared << " feasible");
    CHECK(feasible > 0);
    CHECK(feasible < compared);
}

TEST_CASE("a term added through the registry is evaluated, weighted and named",
          "[path_planning][cost_terms]") {
    testing::TemporaryFolder folder;
    const Registry registry = registry_with_climb();
    const UavPathProblem plain = make_uav_path_problem(folder.write("a.yaml", scenario_text("")));
    const UavPathProblem climb =
        make_uav_path_problem(folder.write("b.yaml", scenario_text("cost: {terms: [climb]}\n")),
                              std::nullopt, 0, UavPathProblem::default_corridor, &registry);
    const UavPathProblem weighted = make_uav_path_problem(
        folder.write("c.yaml", scenario_text("cost: {terms: [climb], weights: {climb: 0.5}}\n")),
        std::nullopt, 0, UavPathProblem::default_corridor, &registry);
    REQUIRE(climb.cost().terms().size() == 5);
    CHECK(climb.cost().terms()[4].key == "climb");
    std::size_t feasible = 0;
    for (const auto& x : random_paths(plain, 100)) {
        const CostBreakdown a = plain.breakdown(x), b = climb.breakdown(x);
        REQUIRE(b.terms.size() == 5);
        CHECK(b.feasible == a.feasible);
        if (!a.feasible) continue;
        ++feasible;
        // Its default weight 3, then the scenario's 0.5.
        CHECK(b.total == Approx(a.total + 3.0 * b.terms[4]).epsilon(1e-12));
        CHECK(weighted.evaluate(x) == Approx(a.total + 0.5 * b.terms[4]).epsilon(1e-12));
        CHECK(climb.terms(x).terms[4].name == "climb");
    }
    CHECK(feasible > 0);
}

// A term that reads the altitudes and checks them: each interior waypoint's z must be its height
// above the ground plus the ground under it, for the path being evaluated now.
class AltitudeSpyTerm final : public CopyablePathCostTerm<AltitudeSpyTerm> {
  public:
    AltitudeSpyTerm(std::shared_ptr<const Terrain> terrain, std::shared_ptr<std::size_t> wrong)
        : terrain_(std::move(terrain)), wrong_(std::move(wrong)) {}
    TermValue evaluate(const PathGeometry& path, bool, double&) const override {
        for (std::size_t k = 1; k + 1 < path.points(); ++k)
            *wrong_ += path.z[k] != path.agl[k] + terrain_->height_at(path.x[k], path.y[k]);
        return {0.0, 0.0};
    }

  private:
    std::shared_ptr<const Terrain> terrain_;
    std::shared_ptr<std::size_t> wrong_;
};

TEST_CASE("terms of the plane go before the altitudes are read; a term that reads them gets them",
          "[path_planning][cost_terms]") {
    // The threats term reads no altitude unless a threat has a top, so the safe cost evaluates
    // it before the DEM lookups (SafeCost::load_altitudes_for); every term that reads altitudes
    // must still see the current path's, whether or not the threats stopped an evaluation early.
    testing::TemporaryFolder folder;
    auto wrong = std::make_shared<std::size_t>(0);
    const Registry registry =
        registry_with_term("altitude-spy", "checks z", [wrong](const CostTermContext& c) {
            return std::make_unique<AltitudeSpyTerm>(c.model.terrain, wrong);
        });
    for (const bool top : {false, true}) {
        std::string text = scenario_text("cost: {terms: [{name: altitude-spy}]}\n");
        if (top) text.replace(text.find("radius: 150}"), 12, "radius: 150, height: 120}");
        const UavPathProblem problem =
            make_uav_path_problem(folder.write("spy.yaml", text), std::nullopt, 0,
                                  UavPathProblem::default_corridor, &registry);
        std::size_t feasible = 0, infeasible = 0;
        for (const auto& x : random_paths(problem, 300)) {
            const CostBreakdown b = problem.breakdown(x);
            (b.feasible ? feasible : infeasible) += 1;
            problem.evaluate(x);
            problem.evaluate_constrained(x);
        }
        INFO((top ? "a threat with a top: " : "no top: ")
             << feasible << " feasible, " << infeasible << " infeasible paths");
        CHECK(feasible > 0);
        CHECK(infeasible > 0);
        CHECK(*wrong == 0);
    }
}

// A soft term that counts its evaluations.
class CountingTerm final : public CopyablePathCostTerm<CountingTerm> {
  public:
    explicit CountingTerm(std::shared_ptr<std::size_t> calls) : calls_(std::move(calls)) {}
    TermValue evaluate(const PathGeometry&, bool, double&) const override {
        ++*calls_;
        return {1.0, 1.0};
    }

  private:
    std::shared_ptr<std::size_t> calls_;
};

TEST_CASE("under Deb's rules a path with a violation is judged without its soft terms",
          "[path_planning][cost_terms][constraints]") {
    // CostOfInfeasible::skippable (what the Run asks for under deb and death): the violation is
    // the same bits, the cost of a feasible path too; an infeasible path's soft terms are not
    // evaluated and its cost is +inf, which no verdict of those rules reads.
    testing::TemporaryFolder folder;
    auto calls = std::make_shared<std::size_t>(0);
    const Registry registry = registry_with_term(
        "counter", "counts its calls",
        [calls](const CostTermContext&) { return std::make_unique<CountingTerm>(calls); });
    const UavPathProblem problem = make_uav_path_problem(
        folder.write("count.yaml", scenario_text("cost: {terms: [{name: counter}]}\n")),
        std::nullopt, 0, UavPathProblem::default_corridor, &registry);
    const ConstraintHandling deb{ConstraintRule::deb}, death{ConstraintRule::death};
    std::size_t feasible = 0, infeasible = 0;
    for (const auto& x : random_paths(problem, 300)) {
        const std::size_t before = *calls;
        const ConstrainedCost full = problem.evaluate_constrained(x, CostOfInfeasible::needed);
        REQUIRE(*calls == before + 1);
        const ConstrainedCost lazy = problem.evaluate_constrained(x, CostOfInfeasible::skippable);
        CHECK(same_bits(lazy.violation, full.violation));
        if (full.violation > 0.0) {
            ++infeasible;
            CHECK(*calls == before + 1);  // the soft term was left out
            CHECK(lazy.cost == infinity);
            CHECK(std::isfinite(full.cost));  // what the penalty rule reads
        } else {
            ++feasible;
            CHECK(*calls == before + 2);
            CHECK(same_bits(lazy.cost, full.cost));
        }
        CHECK(judge(lazy, deb) == judge(full, deb));
        CHECK(judge(lazy, death) == judge(full, death));
    }
    INFO(feasible << " feasible, " << infeasible << " infeasible paths");
    CHECK(feasible > 0);
    CHECK(infeasible > 0);
}

TEST_CASE("a hard term added through the registry makes paths infeasible with its violation",
          "[path_planning][cost_terms]") {
    testing::TemporaryFolder folder;
    const Registry registry = registry_with_climb();
    const UavPathProblem plain = make_uav_path_problem(folder.write("a.yaml", scenario_text("")));
    const UavPathProblem limited = make_uav_path_problem(
        folder.write("b.yaml", scenario_text("cost: {terms: [{name: climb, limit: 150}]}\n")),
        std::nullopt, 0, UavPathProblem::default_corridor, &registry);
    std::size_t over = 0, under = 0;
    for (const auto& x : random_paths(plain, 200)) {
        const CostBreakdown a = plain.breakdown(x), b = limited.breakdown(x);
        if (!a.feasible) continue;
        if (b.terms[4] == infinity) {
            ++over;
            CHECK_FALSE(b.feasible);
            CHECK(limited.evaluate(x) == infinity);
            CHECK(b.violation > 0.0);
            // The relaxed total counts the climb at its value: finite, what Deb's rules compare.
            CHECK(std::isfinite(b.relaxed_total));
            CHECK(limited.evaluate_constrained(x).violation == b.violation);
        } else {
            ++under;
            CHECK(b.feasible);
            CHECK(b.violation == 0.0);
        }
    }
    INFO(over << " paths over the limit, " << under << " under");
    CHECK(over > 0);
    CHECK(under > 0);
}

TEST_CASE("a scenario's cost terms and weights are checked, naming the file and key",
          "[path_planning][cost_terms]") {
    testing::TemporaryFolder folder;
    const Registry registry = registry_with_climb();
    SECTION("an unknown term, with the known ones") {
        const std::string e =
            error_of(folder.write("a.yaml", scenario_text("cost: {terms: [clmb]}\n")), &registry);
        CHECK_THAT(e, Catch::Contains("a.yaml") && Catch::Contains("cost.terms[0]") &&
                          Catch::Contains("unknown cost term 'clmb'") && Catch::Contains("climb"));
    }
    SECTION("a plugin's term without its plugin") {
        const std::string e =
            error_of(folder.write("b.yaml", scenario_text("cost: {terms: [climb]}\n")));
        CHECK_THAT(e, Catch::Contains("unknown cost term 'climb'"));
    }
    SECTION("a weight for a term the scenario does not have") {
        const std::string e = error_of(
            folder.write("c.yaml", scenario_text("cost: {weights: {climb: 1}}\n")), &registry);
        CHECK_THAT(e, Catch::Contains("cost.weights.climb") &&
                          Catch::Contains("add 'climb' under cost: terms:"));
    }
    SECTION("a negative or missing weight") {
        CHECK_THAT(
            error_of(folder.write("d.yaml", scenario_text("cost: {weights: {length: -1}}\n"))),
            Catch::Contains("cost.weights.length"));
        CHECK_THAT(error_of(folder.write("e.yaml", scenario_text("cost: {weights: [5, 1, 10]}\n"))),
                   Catch::Contains("four weights"));
    }
    SECTION("a term twice, and a parameter it does not have") {
        CHECK_THAT(
            error_of(folder.write("f.yaml", scenario_text("cost: {terms: [climb, climb]}\n")),
                     &registry),
            Catch::Contains("asked for twice"));
        CHECK_THAT(
            error_of(
                folder.write("g.yaml", scenario_text("cost: {terms: [{name: climb, limt: 3}]}\n")),
                &registry),
            Catch::Contains("cost.terms[0].limt") && Catch::Contains("limit"));
        CHECK_THAT(
            error_of(folder.write("h.yaml",
                                  scenario_text("cost: {terms: [{name: climb, limit: -3}]}\n")),
                     &registry),
            Catch::Contains("limit"));
    }
}

TEST_CASE("the registry lists cost terms with their origin, and refuses a second of a name",
          "[path_planning][cost_terms]") {
    Registry r = registry_with_climb();
    std::vector<std::string> names;
    for (const CostTermEntry* e : cost_terms(r))
        names.push_back(e->info.name);
    CHECK(names == std::vector<std::string>{"altitude", "climb", "length", "no-fly-zones",
                                            "smoothness", "threats"});
    CHECK(find_cost_term(r, "climb")->origin == "test plugin");
    CHECK(find_cost_term(r, "length")->key == "F1");
    CHECK_THROWS_WITH(register_cost_terms(r), Catch::Contains("already registered"));
}

namespace {

// Flat ground placed on Earth, from (100, y) to (1900, y), one waypoint; `cost` appended.
std::string placed_scenario(double y, const std::string& cost) {
    return fmt::format(
        "mode: safe\n"
        "terrain: {{type: flat, height: 0, width: 2000, depth: 2000, resolution: 10, "
        "origin: {{latitude: -33.87643, longitude: 151.191778}}}}\n"
        "start: [100, {}, 150]\ngoal: [1900, {}, 150]\nnodes: 3\n"
        "altitude: {{min: 100, max: 200}}\nthreats: []\n{}",
        y, y, cost);
}

// A GeoJSON square [900, 1100] x [900, 1100] of the map, its corners converted to WGS84
// through the terrain's own frame (as an operator's GIS would give them).
std::filesystem::path write_square(const testing::TemporaryFolder& folder) {
    const UavPathProblem p =
        make_uav_path_problem(folder.write("plain.yaml", placed_scenario(1000, "")));
    const GeographicFrame frame(*p.model().terrain, CostMode::safe);
    nlohmann::json ring = nlohmann::json::array();
    for (const auto& [x, y] : std::vector<std::pair<double, double>>{
             {900, 900}, {1100, 900}, {1100, 1100}, {900, 1100}, {900, 900}}) {
        const GeographicPoint g = frame.to_geographic(x, y);
        ring.push_back({g.longitude, g.latitude});
    }
    const nlohmann::json collection = {
        {"type", "FeatureCollection"},
        {"features",
         {{{"type", "Feature"},
           {"properties", nlohmann::json::object()},
           {"geometry", {{"type", "Polygon"}, {"coordinates", {ring}}}}}}}};
    return folder.write("zones.geojson", collection.dump());
}

}  // namespace

TEST_CASE("no-fly zones from a GeoJSON file: entering one is infeasible by its depth",
          "[path_planning][cost_terms][no_fly_zones]") {
    testing::TemporaryFolder folder;
    write_square(folder);
    const UavPathProblem p = make_uav_path_problem(folder.write(
        "zones.yaml",
        placed_scenario(1000, "cost: {terms: [{name: no-fly-zones, file: zones.geojson}]}\n")));
    REQUIRE(p.cost().terms().size() == 5);
    CHECK(p.cost().terms()[4].key == "no-fly-zones");
    // Straight through the square: 200 m inside it, on the two segments.
    const CostBreakdown through = p.breakdown(std::vector<double>{1000.0, 1000.0, 150.0});
    CHECK_FALSE(through.feasible);
    CHECK(through.terms[4] == infinity);
    CHECK(through.violation == Approx(200.0).epsilon(1e-6));
    CHECK(p.evaluate(std::vector<double>{1000.0, 1000.0, 150.0}) == infinity);
    // Nearer the edge, less deep: a waypoint that cuts the square's corner only.
    const CostBreakdown corner = p.breakdown(std::vector<double>{1000.0, 1105.0, 150.0});
    CHECK_FALSE(corner.feasible);
    CHECK(corner.violation > 0.0);
    CHECK(corner.violation < through.violation);
    // Around it: feasible, and the term costs nothing.
    const CostBreakdown around = p.breakdown(std::vector<double>{1000.0, 1700.0, 150.0});
    CHECK(around.feasible);
    CHECK(around.terms[4] == 0.0);
    CHECK(around.violation == 0.0);
}

TEST_CASE("no-fly zones keep a margin, and a bad file or an unplaced terrain is named",
          "[path_planning][cost_terms][no_fly_zones]") {
    testing::TemporaryFolder folder;
    write_square(folder);
    SECTION("20 m from the square with a 50 m margin: 30 m short on each segment") {
        const UavPathProblem p = make_uav_path_problem(
            folder.write("margin.yaml", placed_scenario(1120,
                                                        "cost: {terms: [{name: no-fly-zones, file: "
                                                        "zones.geojson, margin: 50}]}\n")));
        const CostBreakdown b = p.breakdown(std::vector<double>{1000.0, 1120.0, 150.0});
        CHECK_FALSE(b.feasible);
        CHECK(b.violation == Approx(2 * 30.0).epsilon(1e-6));
        const UavPathProblem narrow = make_uav_path_problem(
            folder.write("narrow.yaml", placed_scenario(1120,
                                                        "cost: {terms: [{name: no-fly-zones, file: "
                                                        "zones.geojson, margin: 10}]}\n")));
        CHECK(narrow.breakdown(std::vector<double>{1000.0, 1120.0, 150.0}).feasible);
    }
    SECTION("a missing file") {
        CHECK_THAT(error_of(folder.write(
                       "missing.yaml", placed_scenario(1000,
                                                       "cost: {terms: [{name: no-fly-zones, file: "
                                                       "nowhere.geojson}]}\n"))),
                   Catch::Contains("cost.terms[0]") && Catch::Contains("nowhere.geojson"));
    }
    SECTION("points instead of polygons") {
        folder.write("points.geojson",
                     R"({"type": "FeatureCollection", "features": [{"type": "Feature",
                        "properties": {}, "geometry": {"type": "Point",
                        "coordinates": [151.2, -33.87]}}]})");
        CHECK_THAT(error_of(folder.write(
                       "points.yaml", placed_scenario(1000,
                                                      "cost: {terms: [{name: no-fly-zones, file: "
                                                      "points.geojson}]}\n"))),
                   Catch::Contains("not a polygon"));
    }
    SECTION("a terrain with no place on Earth") {
        CHECK_THAT(error_of(folder.write("unplaced.yaml",
                                         scenario_text("cost: {terms: [{name: no-fly-zones, "
                                                       "file: zones.geojson}]}\n"))),
                   Catch::Contains("cost.terms[0]") && Catch::Contains("no-fly-zones"));
    }
}
