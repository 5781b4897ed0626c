// Reference mode against the public MATLAB code: the 300 paths of
// ../shared/data/reference/spso_reference_costs_dev.csv, decoded and costed, agree to 1e-9.

#include "path_planning_support.hpp"
#include "shared_data.hpp"

#include "starling/core/encodings/register.hpp"
#include "starling/core/registry.hpp"
#include "starling/path_planning/problem/uav_path_problem.hpp"

#include <fmt/format.h>

#include <cstring>

using namespace starling;
using namespace starling::path_planning;
using starling::testing::agrees;

namespace {

constexpr std::size_t waypoints = 10;

Vector genotype_of(const testing::CsvTable& table, std::size_t row) {
    Vector g(3 * waypoints);
    for (std::size_t k = 0; k < waypoints; ++k) {
        g[Eigen::Index(3 * k)] = table.number(row, fmt::format("r{}", k + 1));
        g[Eigen::Index(3 * k + 1)] = table.number(row, fmt::format("psi{}", k + 1));
        g[Eigen::Index(3 * k + 2)] = table.number(row, fmt::format("phi{}", k + 1));
    }
    return g;
}

}  // namespace

TEST_CASE("reference mode reproduces the public code on all 300 reference paths") {
    const auto dem = testing::require_shared_file("data/ChrismasTerrain.tif");
    const auto csv = testing::require_shared_file("data/reference/spso_reference_costs_dev.csv");
    if (dem.empty() || csv.empty()) return;

    Registry registry;
    encodings::register_components(registry);
    const AnyProblem problem =
        make_uav_path_problem(testing::source_path("configs/scenarios/christmas-ref.yaml"));
    const auto* uav = problem.extract<UavPathProblem>();
    REQUIRE(uav != nullptr);
    REQUIRE(uav->model().mode == CostMode::reference);
    const AnyEncoding encoding = make_encoding(registry, "spherical-chain", problem);

    // The search box the README gives for the public code.
    const Bounds& box = encoding.genotype_bounds();
    REQUIRE(box.size() == 3 * waypoints);
    CHECK(agrees(box.upper[0], 184.39088914585773, 1e-15));
    CHECK(box.lower[0] == 0.0);
    // phi0 - pi/4, phi0 = atan2(goal - start) = 0.862...: starling's arc tangent (SLEEF's, the
    // same on every machine) is within 1 ulp of MATLAB's, 1.1e-16, which is 1.4e-15 of this
    // small difference; so the bound is checked to two ulps of phi0.
    CHECK(std::abs(box.lower[2] - 0.076771891269778125) <= 2.3e-16);
    CHECK(agrees(box.upper[2], 1.6475682180646747, 1e-15));
    CHECK(agrees(box.upper[1], 0.78539816339744828, 1e-15));

    const testing::CsvTable table = testing::read_csv(csv);
    REQUIRE(table.rows.size() == 300);
    std::size_t infinite = 0, disagreements = 0;
    double worst = 0.0;
    Vector decision(problem.dimension());
    for (std::size_t row = 0; row < table.rows.size(); ++row) {
        const Vector g = genotype_of(table, row);
        encoding.decode(as_span(g), as_span(decision));
        for (std::size_t k = 0; k < waypoints; ++k)
            for (std::size_t axis = 0; axis < 3; ++axis) {
                const double expected = table.number(row, fmt::format("{}{}", "xyz"[axis], k + 1));
                const double value = decision[Eigen::Index(3 * k + axis)];
                if (!agrees(value, expected)) {
                    ++disagreements;
                    UNSCOPED_INFO("row " << row + 1 << " "
                                         << "xyz"[axis] << k + 1 << ": " << value << " vs "
                                         << expected);
                }
            }
        const CostBreakdown b = uav->breakdown(as_span(decision));
        const double values[5] = {b.terms[0], b.terms[1], b.terms[2], b.terms[3], b.total};
        const char* names[5] = {"J1", "J2", "J3", "J4", "cost"};
        for (std::size_t i = 0; i < 5; ++i) {
            const double expected = table.number(row, names[i]);
            if (!agrees(values[i], expected)) {
                ++disagreements;
                UNSCOPED_INFO(fmt::format("row {} {}: {:.17g} vs {:.17g}", row + 1, names[i],
                                          values[i], expected));
            } else if (std::isfinite(expected) && expected != 0.0) {
                worst = std::max(worst, std::abs(values[i] - expected) / std::abs(expected));
            }
        }
        CHECK(b.feasible == std::isfinite(table.number(row, "cost")));
        CHECK(problem.evaluate(as_span(decision)) == b.total);  // the fast path agrees too
        if (!std::isfinite(b.total)) ++infinite;
    }
    INFO("largest relative difference " << worst);
    CHECK(disagreements == 0);
    CHECK(infinite == 164);  // as the README counts
    WARN("reference parity: largest relative difference on finite values " << worst);
}

TEST_CASE(
    "reference mode's violation is positive exactly on the public code's infinite rows, "
    "with or without the cost of an infeasible path") {
    const auto dem = testing::require_shared_file("data/ChrismasTerrain.tif");
    const auto csv = testing::require_shared_file("data/reference/spso_reference_costs_dev.csv");
    if (dem.empty() || csv.empty()) return;

    Registry registry;
    encodings::register_components(registry);
    const AnyProblem problem =
        make_uav_path_problem(testing::source_path("configs/scenarios/christmas-ref.yaml"));
    const auto& uav = *problem.extract<UavPathProblem>();
    const AnyEncoding encoding = make_encoding(registry, "spherical-chain", problem);
    const testing::CsvTable table = testing::read_csv(csv);
    Vector decision(Eigen::Index(problem.dimension()));
    std::size_t infeasible = 0;
    for (std::size_t row = 0; row < table.rows.size(); ++row) {
        INFO("reference row " << table.number(row, "id"));
        const Vector g = genotype_of(table, row);
        encoding.decode(as_span(g), as_span(decision));
        const double cost = table.number(row, "cost");
        const ConstrainedCost c = uav.evaluate_constrained(as_span(decision));
        REQUIRE(std::isfinite(c.cost));  // finite even for a collision: the penalty adds to it
        if (std::isfinite(cost)) {
            CHECK(c.violation == 0.0);
            CHECK(c.cost == uav.evaluate(as_span(decision)));  // bit for bit on feasible paths
        } else {
            ++infeasible;
            CHECK(c.violation > 0.0);
            // Each colliding segment-threat pair counts the band's edge value, 10 px, in J2.
            CHECK(c.cost > 5.0 * table.number(row, "J1"));
        }
        // The death penalty of the violation is the public code's cost.
        const Fitness death = judge(c, ConstraintHandling{ConstraintRule::death});
        CHECK((std::isfinite(cost) ? death.value == c.cost : std::isinf(death.value)));
        // What Deb's rules ask for: the same violation, and the cost only of a feasible path.
        const ConstrainedCost lazy =
            uav.evaluate_constrained(as_span(decision), CostOfInfeasible::skippable);
        CHECK(std::memcmp(&lazy.violation, &c.violation, sizeof(double)) == 0);
        CHECK((c.violation > 0.0 ? std::isinf(lazy.cost) : lazy.cost == c.cost));
        const ConstraintHandling deb{ConstraintRule::deb};
        CHECK(judge(lazy, deb) == judge(c, deb));
    }
    CHECK(infeasible == 164);
}
