// The GA's path operators (Roberge et al. 2013) on a cartesian path genotype.

#include "path_planning_support.hpp"

#include "starling/core/error.hpp"
#include "starling/path_planning/problem/path_operators.hpp"
#include "starling/path_planning/problem/uav_path_problem.hpp"
#include "starling/path_planning/register.hpp"

using namespace starling;
using namespace starling::path_planning;

namespace {

struct Fixture {
    testing::TemporaryFolder folder;
    UavPathProblem problem;
    std::optional<ChainAnchor> anchor;
    std::string encoding = "cartesian";

    Fixture()
        : problem(make_uav_path_problem(
              folder.write("flat.yaml",
                           "terrain: {type: flat, width: 1000, depth: 1000, resolution: 10}\n"
                           "start: [0, 0, 150]\ngoal: [1000, 0, 150]\nnodes: 6\n"))),
          anchor(problem.anchor()) {}

    VariationContext context() const { return {problem.bounds(), anchor, encoding}; }
};

Eigen::Vector3d point(const std::vector<double>& g, std::size_t k) {
    return {g[3 * k], g[3 * k + 1], g[3 * k + 2]};
}

// Waypoints (200, 100), (400, 300), (600, 100), (800, 300), z 150..180.
std::vector<double> zigzag() {
    return {200, 100, 150, 400, 300, 160, 600, 100, 170, 800, 300, 180};
}

}  // namespace

TEST_CASE("path-delete-node puts one waypoint on the line between its neighbours",
          "[path_planning][operators]") {
    Fixture f;
    const PathDeleteNode op;
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
        Random random(seed);
        std::vector<double> g = zigzag();
        const std::vector<double> before = g;
        op.apply(g, f.context(), random);
        std::size_t changed = 0;
        for (std::size_t k = 0; k < 4; ++k) {
            if (point(g, k) == point(before, k)) continue;
            ++changed;
            const Eigen::Vector3d prev =
                k == 0 ? Eigen::Vector3d(f.anchor->origin) : point(before, k - 1);
            const Eigen::Vector3d next =
                k == 3 ? Eigen::Vector3d(f.anchor->target) : point(before, k + 1);
            CHECK((point(g, k) - 0.5 * (prev + next)).norm() == Approx(0.0).margin(1e-9));
        }
        CHECK(changed == 1);
        CHECK(f.problem.bounds().contains(g));
    }
}

TEST_CASE("path-merge-nodes merges two consecutive waypoints at their midpoint",
          "[path_planning][operators]") {
    Fixture f;
    const PathMergeNodes op;
    Random random(3);
    std::vector<double> g = zigzag();
    const std::vector<double> before = g;
    op.apply(g, f.context(), random);
    // Exactly one k has point k = midpoint of the old k, k + 1 and point k + 1 on the way on.
    std::size_t found = 0;
    for (std::size_t k = 0; k + 1 < 4; ++k) {
        const Eigen::Vector3d merged = 0.5 * (point(before, k) + point(before, k + 1));
        if ((point(g, k) - merged).norm() > 1e-9) continue;
        const Eigen::Vector3d next =
            k + 2 < 4 ? point(before, k + 2) : Eigen::Vector3d(f.anchor->target);
        CHECK((point(g, k + 1) - 0.5 * (merged + next)).norm() == Approx(0.0).margin(1e-9));
        ++found;
    }
    CHECK(found == 1);
}

TEST_CASE("path-add-node replaces the most redundant waypoint by a new one",
          "[path_planning][operators]") {
    Fixture f;
    const PathAddNode op(0.5);
    // Waypoint 2 (600, 300, 170) lies on the segment from waypoint 1 (400, 300, 160) to
    // waypoint 3 (800, 300, 180): it is the redundant one; the others bend the path.
    const std::vector<double> start{200, 100, 150, 400, 300, 160, 600, 300, 170, 800, 300, 180};
    for (std::uint64_t seed = 0; seed < 20; ++seed) {
        Random random(seed);
        std::vector<double> g = start;
        op.apply(g, f.context(), random);
        CHECK(f.problem.bounds().contains(g));
        // Every other old waypoint is still there, in order.
        std::vector<Eigen::Vector3d> kept;
        for (std::size_t k = 0; k < 4; ++k)
            if (k != 2) kept.push_back(point(start, k));
        std::size_t matched = 0;
        for (std::size_t k = 0; k < 4 && matched < kept.size(); ++k)
            if ((point(g, k) - kept[matched]).norm() < 1e-9) ++matched;
        CHECK(matched == kept.size());
    }
    // Deterministic from the seed.
    Random a(9), b(9);
    std::vector<double> ga = start, gb = start;
    op.apply(ga, f.context(), a);
    op.apply(gb, f.context(), b);
    CHECK(ga == gb);
}

TEST_CASE("path operators refuse other encodings and non-path problems",
          "[path_planning][operators]") {
    Fixture f;
    Random random(1);
    std::vector<double> g = zigzag();
    f.encoding = "spherical-chain";
    for (const VariationOperator* op : std::initializer_list<const VariationOperator*>{
             new PathDeleteNode, new PathMergeNodes, new PathAddNode}) {
        CHECK_THROWS_WITH(op->apply(g, f.context(), random),
                          Catch::Contains("cartesian") && Catch::Contains("spherical-chain"));
        delete op;
    }
    f.encoding = "cartesian";
    f.anchor.reset();
    CHECK_THROWS_WITH(PathDeleteNode().apply(g, f.context(), random),
                      Catch::Contains("path problem"));
}

TEST_CASE("path operators are registered by name", "[path_planning][operators]") {
    Registry registry;
    register_components(registry);
    Fixture f;
    for (const char* name : {"path-add-node", "path-delete-node", "path-merge-nodes"}) {
        const OperatorEntry& entry = registry.variation_operator(name);
        const auto op = entry.make(default_parameters(entry.info));
        CHECK(op->name() == name);
        Random random(5);
        std::vector<double> g = zigzag();
        op->apply(g, f.context(), random);
        CHECK(f.problem.bounds().contains(g));
    }
}
