// The uav-path problem: encodings on it, its bounds and anchor, what it tells reports, and a
// short reproducible SPSO run.

#include "path_planning_support.hpp"
#include "shared_data.hpp"

#include "starling/algorithms/pso.hpp"
#include "starling/core/encodings/register.hpp"
#include "starling/core/solve.hpp"
#include "starling/path_planning/problem/uav_path_problem.hpp"
#include "starling/path_planning/register.hpp"

using namespace starling;
using namespace starling::path_planning;

namespace {

std::filesystem::path scenario(const std::string& name) {
    return testing::source_path("configs/scenarios/" + name + ".yaml");
}

}  // namespace

TEST_CASE("cartesian, phase-angle and spherical-chain all work on uav-path",
          "[path_planning][problem]") {
    Registry registry;
    encodings::register_components(registry);
    for (std::size_t nodes : {12u, 22u}) {
        const AnyProblem problem =
            make_uav_path_problem(scenario("synthetic-1"), std::nullopt, nodes);
        REQUIRE(problem.dimension() == 3 * (nodes - 2));
        for (const char* name : {"cartesian", "phase-angle", "spherical-chain"}) {
            INFO(name << ", n = " << nodes);
            const AnyEncoding encoding = make_encoding(registry, name, problem);
            Random random(nodes);
            const Bounds& box = encoding.genotype_bounds();
            Vector g(box.size()), x(problem.dimension());
            for (int trial = 0; trial < 200; ++trial) {
                for (std::size_t d = 0; d < box.size(); ++d)
                    g[Eigen::Index(d)] =
                        random.uniform(box.lower[Eigen::Index(d)], box.upper[Eigen::Index(d)]);
                encoding.decode(as_span(g), as_span(x));
                REQUIRE(problem.bounds().contains(as_span(x)));
                const Evaluation e = problem.terms(as_span(x));
                REQUIRE(e.terms.size() == 4);
                CHECK(e.terms[0].name == "F1");
                CHECK(e.feasible == std::isfinite(e.fitness));
            }
        }
    }
}

TEST_CASE("the anchor gives the spherical chain the paper's box", "[path_planning][problem]") {
    Registry registry;
    encodings::register_components(registry);
    const AnyProblem problem = make_uav_path_problem(scenario("synthetic-1"));
    const auto anchor = problem.anchor();
    REQUIRE(anchor);
    CHECK(anchor->azimuth_convention == "standard");
    const auto& m = problem.extract<UavPathProblem>()->model();
    const double distance = std::hypot(m.goal[0] - m.start[0], m.goal[1] - m.start[1]);
    const double bearing = std::atan2(m.goal[1] - m.start[1], m.goal[0] - m.start[0]);
    const AnyEncoding chain = make_encoding(registry, "spherical-chain", problem);
    const Bounds& box = chain.genotype_bounds();
    CHECK(box.upper[0] == Approx(2 * distance / 10));
    CHECK(box.lower[1] == Approx(-M_PI / 4));
    CHECK(box.lower[2] == Approx(bearing - M_PI / 4));
    CHECK(box.upper[2] == Approx(bearing + M_PI / 4));
    // Standard convention: a step at the bearing heads straight for the goal.
    Vector g = (box.lower + box.upper) / 2, x(problem.dimension());
    for (Eigen::Index k = 0; k < 10; ++k) {
        g[3 * k] = distance / 11;
        g[3 * k + 1] = 0;
        g[3 * k + 2] = bearing;
    }
    chain.decode(as_span(g), as_span(x));
    CHECK(x[27] == Approx(m.start[0] + 10 * (m.goal[0] - m.start[0]) / 11));
    CHECK(x[28] == Approx(m.start[1] + 10 * (m.goal[1] - m.start[1]) / 11));
}

TEST_CASE("describe_solution and metadata follow docs/results-format.md",
          "[path_planning][problem]") {
    const AnyProblem problem = make_uav_path_problem(scenario("synthetic-1"));
    const auto& m = problem.extract<UavPathProblem>()->model();
    Vector x(problem.dimension());
    for (Eigen::Index k = 0; k < 10; ++k) {
        const double t = double(k + 1) / 11;
        x[3 * k] = m.start[0] + t * (m.goal[0] - m.start[0]);
        x[3 * k + 1] = m.start[1] + t * (m.goal[1] - m.start[1]);
        x[3 * k + 2] = 150;
    }
    const nlohmann::json solution = problem.describe_solution(as_span(x));
    REQUIRE(solution["path"].size() == 12);
    CHECK(solution["path"][0]["x"] == m.start[0]);
    CHECK(solution["path"][11]["y"] == m.goal[1]);
    const double ground = m.terrain->height_at(x[0], x[1]);
    CHECK(solution["path"][1]["amsl"].get<double>() == Approx(150 + ground));
    CHECK(solution["path"][1]["agl"] == 150.0);

    const nlohmann::json meta = problem.metadata();
    for (const char* key : {"kind", "scenario", "dem", "mode", "units", "start", "goal", "altitude",
                            "threats", "danger_distance", "drone_size", "terrain"})
        CHECK(meta.contains(key));
    CHECK(meta["kind"] == "uav-path");
    CHECK(meta["dem"].is_null());
    CHECK(meta["mode"] == "safe");
    CHECK(meta["units"]["xy"] == "m");
    CHECK(meta["threats"][0].contains("top"));
    const auto& terrain = meta["terrain"];
    CHECK(terrain["x"].size() <= 256);
    CHECK(terrain["y"].size() <= 256);
    CHECK(terrain["height"].size() == terrain["y"].size());
    CHECK(terrain["height"][0].size() == terrain["x"].size());
}

TEST_CASE("a short SPSO run on christmas-ref is reproducible and finds a finite cost",
          "[path_planning][problem]") {
    if (testing::require_shared_file("data/ChrismasTerrain.tif").empty()) return;
    Registry registry;
    encodings::register_components(registry);
    const AnyProblem problem = make_uav_path_problem(scenario("christmas-ref"));
    const AnyEncoding encoding = make_encoding(registry, "spherical-chain", problem);
    algorithms::Pso::Settings settings;
    settings.population = 60;
    const AnyOptimizer pso{algorithms::Pso(settings)};
    Termination t;
    t.iterations = 40;
    const RunResult a = solve(problem, encoding, pso, t, 42);
    const RunResult b = solve(problem, encoding, pso, t, 42);
    CHECK(a.best_fitness == b.best_fitness);
    CHECK(a.best_genotype == b.best_genotype);
    CHECK(std::isfinite(a.best_fitness));
    CHECK(a.evaluation.feasible);
    CHECK(a.evaluation.fitness == a.best_fitness);
}
