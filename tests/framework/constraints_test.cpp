// The constraint rules (constraints.hpp) and how the Run applies them and the initial
// distribution (run_settings.hpp).

#include "starling/core/encodings/cartesian.hpp"
#include "starling/core/run_settings.hpp"
#include "starling/core/solve.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

using namespace starling;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

ConstraintHandling rule(ConstraintRule r, double weight = 1000.0) {
    return {r, weight};
}

// x in [0, 10]: cost x, violation max(0, 5 - x) (feasible from 5 on); offers its own start at 9.
struct HalfLine {
    Bounds box = Bounds::uniform(1, 0.0, 10.0);
    std::string name() const { return "half-line"; }
    std::size_t dimension() const { return 1; }
    const Bounds& bounds() const { return box; }
    ConstrainedCost evaluate_constrained(std::span<const double> x) const {
        return {x[0], std::max(0.0, 5.0 - x[0])};
    }
    double evaluate(std::span<const double> x) const { return x[0] < 5.0 ? inf : x[0]; }
    void sample_initial(std::span<double> x, Random& rng) const { x[0] = rng.uniform(8.5, 9.5); }
};

// The same problem without a violation measure.
struct BlindHalfLine {
    Bounds box = Bounds::uniform(1, 0.0, 10.0);
    std::string name() const { return "blind-half-line"; }
    std::size_t dimension() const { return 1; }
    const Bounds& bounds() const { return box; }
    double evaluate(std::span<const double> x) const { return x[0] < 5.0 ? inf : x[0]; }
};

// HalfLine with the second form of evaluate_constrained: it notes what the run asked for, and
// leaves out the cost of an infeasible point when allowed to.
struct NotingHalfLine : HalfLine {
    std::shared_ptr<std::vector<CostOfInfeasible>> asked =
        std::make_shared<std::vector<CostOfInfeasible>>();
    std::string name() const { return "noting-half-line"; }
    using HalfLine::evaluate_constrained;
    ConstrainedCost evaluate_constrained(std::span<const double> x, CostOfInfeasible need) const {
        asked->push_back(need);
        const ConstrainedCost c = evaluate_constrained(x);
        return need == CostOfInfeasible::skippable && c.violation > 0.0
                   ? ConstrainedCost{inf, c.violation}
                   : c;
    }
};

AnyEncoding cartesian_for(const AnyProblem& p) {
    return encodings::Cartesian(EncodingContext{p.bounds(), std::nullopt});
}

RunOptions options_for(ConstraintRule r, Initialization init = Initialization::uniform) {
    RunOptions o;
    o.settings.constraints.rule = r;
    o.settings.initialization = init;
    return o;
}

// Evaluates the given points in one batch under `options`; returns the verdicts and the run.
std::vector<Fitness> judge_points(const AnyProblem& problem, const std::vector<double>& points,
                                  const RunOptions& options, Fitness* best = nullptr) {
    const AnyEncoding e = cartesian_for(problem);
    Run run(problem, e, Termination{1000, {}, {}, {}}, 1, {}, options);
    Matrix G(1, Eigen::Index(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i)
        G(0, Eigen::Index(i)) = points[i];
    std::vector<Fitness> f(points.size());
    run.evaluate(G, f);
    if (best) *best = run.best();
    return f;
}

}  // namespace

TEST_CASE("deb: feasible beats infeasible, feasible by cost, infeasible by violation",
          "[constraints]") {
    const Fitness cheap_infeasible = judge({1.0, 0.5}, rule(ConstraintRule::deb));
    const Fitness worse_infeasible = judge({0.5, 2.0}, rule(ConstraintRule::deb));
    const Fitness feasible = judge({100.0, 0.0}, rule(ConstraintRule::deb));
    const Fitness better_feasible = judge({99.0, 0.0}, rule(ConstraintRule::deb));
    CHECK(feasible < cheap_infeasible);
    CHECK(cheap_infeasible < worse_infeasible);  // violation decides, not the lower cost
    CHECK(better_feasible < feasible);
    CHECK(feasible.feasible());
    CHECK_FALSE(cheap_infeasible.feasible());
    CHECK(feasible.reported() == 100.0);
    CHECK(std::isinf(cheap_infeasible.reported()));
}

TEST_CASE("death: every infeasible solution is +inf and they tie", "[constraints]") {
    const Fitness a = judge({1.0, 0.5}, rule(ConstraintRule::death));
    const Fitness b = judge({0.5, 2.0}, rule(ConstraintRule::death));
    const Fitness feasible = judge({1e9, 0.0}, rule(ConstraintRule::death));
    CHECK(a == b);
    CHECK_FALSE(a < b);
    CHECK_FALSE(b < a);
    CHECK(feasible < a);
    CHECK_FALSE(a.informative());
}

TEST_CASE("penalty: cost plus weight times violation", "[constraints]") {
    const Fitness a = judge({10.0, 0.5}, rule(ConstraintRule::penalty, 4.0));
    CHECK(a.value == 12.0);
    CHECK(a.tier == 0);
    // A light penalty may rank an infeasible solution above a feasible one: that is its nature.
    CHECK(a < judge({13.0, 0.0}, rule(ConstraintRule::penalty, 4.0)));
    CHECK(judge({13.0, 0.0}, rule(ConstraintRule::penalty, 4.0)) <
          judge({10.0, 1.0}, rule(ConstraintRule::penalty, 4.0)));
}

TEST_CASE("NaN costs and violations read as +inf", "[constraints]") {
    const double nan = std::nan("");
    const Fitness f = judge({nan, 0.0}, rule(ConstraintRule::deb));
    CHECK(std::isinf(f.cost));
    CHECK_FALSE(f.feasible());
    const Fitness g = judge({1.0, nan}, rule(ConstraintRule::deb));
    CHECK(std::isinf(g.violation));
    CHECK(f < judge({1.0, 1.0}, rule(ConstraintRule::deb)));  // tier 0 +inf before any violation
}

TEST_CASE("the scalar form of deb keeps its order below 1e15", "[constraints]") {
    const ConstraintHandling deb = rule(ConstraintRule::deb);
    const std::vector<ConstrainedCost> ordered{{-5.0, 0.0}, {1e14, 0.0}, {0.0, 1e-12},
                                               {0.0, 1e-9}, {0.0, 0.3},  {0.0, 1e6}};
    for (std::size_t i = 0; i + 1 < ordered.size(); ++i) {
        INFO(i);
        CHECK(judge(ordered[i], deb) < judge(ordered[i + 1], deb));
        CHECK(scalar_fitness(judge(ordered[i], deb), deb) <
              scalar_fitness(judge(ordered[i + 1], deb), deb));
    }
    CHECK(scalar_fitness(judge({3.0, 0.0}, deb), deb) == 3.0);
    CHECK(scalar_fitness(judge({3.0, 1.0}, rule(ConstraintRule::death)),
                         rule(ConstraintRule::death)) == inf);
}

TEST_CASE("rule names", "[constraints]") {
    for (ConstraintRule r : {ConstraintRule::deb, ConstraintRule::death, ConstraintRule::penalty})
        CHECK(parse_constraint_rule(to_string(r)) == r);
    CHECK_THROWS_WITH(parse_constraint_rule("feasibility"),
                      Catch::Contains("unknown constraint rule 'feasibility'") &&
                          Catch::Contains("deb, death, penalty"));
}

TEST_CASE("the Run judges evaluations by its rule and keeps the best by it", "[constraints][run]") {
    const AnyProblem problem = HalfLine{};
    SECTION("deb: the least violating infeasible point is the best while none is feasible") {
        Fitness best;
        const auto f =
            judge_points(problem, {1.0, 4.0, 2.0}, options_for(ConstraintRule::deb), &best);
        CHECK(f[1] < f[0]);
        CHECK(best.violation == Approx(1.0));
        CHECK(std::isinf(best.reported()));
    }
    SECTION("deb: a feasible point beats them all, the cheapest feasible is best") {
        Fitness best;
        judge_points(problem, {4.9, 9.0, 6.0}, options_for(ConstraintRule::deb), &best);
        CHECK(best.feasible());
        CHECK(best.cost == 6.0);
    }
    SECTION("death: infeasible points carry no ranking, the problem's fast evaluate is used") {
        Fitness best;
        const auto f = judge_points(problem, {1.0, 4.0}, options_for(ConstraintRule::death), &best);
        CHECK(f[0] == f[1]);
        CHECK(std::isinf(f[0].value));
        CHECK(std::isinf(best.value));
    }
    SECTION("penalty: the penalised cost decides") {
        RunOptions o = options_for(ConstraintRule::penalty);
        o.settings.constraints.penalty_weight = 0.5;
        const auto f = judge_points(problem, {4.0, 6.0}, o);
        CHECK(f[0].value == 4.5);
        CHECK(f[0] < f[1]);
    }
}

TEST_CASE("the Run tells the problem whether the rule reads the cost of an infeasible point",
          "[constraints][run]") {
    CHECK(cost_of_infeasible(ConstraintRule::deb) == CostOfInfeasible::skippable);
    CHECK(cost_of_infeasible(ConstraintRule::death) == CostOfInfeasible::skippable);
    CHECK(cost_of_infeasible(ConstraintRule::penalty) == CostOfInfeasible::needed);
    const NotingHalfLine noting;
    const AnyProblem problem = noting;  // the copy shares the notes
    CHECK(problem.measures_violation());
    SECTION("deb: skippable, and the verdicts are those of the full answers") {
        Fitness best;
        const auto f =
            judge_points(problem, {1.0, 4.0, 6.0}, options_for(ConstraintRule::deb), &best);
        CHECK(*noting.asked == std::vector<CostOfInfeasible>(3, CostOfInfeasible::skippable));
        const auto full =
            judge_points(HalfLine{}, {1.0, 4.0, 6.0}, options_for(ConstraintRule::deb));
        CHECK(f == full);
        CHECK(best.cost == 6.0);
    }
    SECTION("penalty: needed, the penalised cost of the infeasible point is its own") {
        RunOptions o = options_for(ConstraintRule::penalty);
        o.settings.constraints.penalty_weight = 0.5;
        const auto f = judge_points(problem, {4.0, 6.0}, o);
        CHECK(*noting.asked == std::vector<CostOfInfeasible>(2, CostOfInfeasible::needed));
        CHECK(f[0].value == 4.5);
    }
}

TEST_CASE("a problem without a violation measure falls back to its cost", "[constraints][run]") {
    const AnyProblem blind = BlindHalfLine{};
    CHECK_FALSE(blind.measures_violation());
    CHECK(AnyProblem(HalfLine{}).measures_violation());
    const AnyEncoding e = cartesian_for(blind);
    Run run(blind, e, Termination{10, {}, {}, {}}, 1, {}, options_for(ConstraintRule::deb));
    Matrix G(1, 2);
    G << 1.0, 7.0;
    std::vector<Fitness> f(2);
    run.evaluate(G, f);
    CHECK(f[1] < f[0]);
    CHECK(run.fell_back_to_cost());
    CHECK(run.best().cost == 7.0);
}

TEST_CASE("initialization: problem draws from the problem's own distribution",
          "[constraints][run]") {
    const AnyProblem problem = HalfLine{};
    const AnyEncoding e = cartesian_for(problem);
    Run from_problem(problem, e, Termination{10, {}, {}, {}}, 3, {},
                     options_for(ConstraintRule::deb, Initialization::problem));
    CHECK(from_problem.initializes_from_problem());
    Matrix G(1, 50);
    from_problem.initialize(G);
    CHECK(G.minCoeff() >= 8.5);
    CHECK(G.maxCoeff() <= 9.5);

    // Uniform draws the box column by column, coordinate by coordinate, with uniform(lo, hi).
    Run uniform(problem, e, Termination{10, {}, {}, {}}, 3, {},
                options_for(ConstraintRule::deb, Initialization::uniform));
    CHECK_FALSE(uniform.initializes_from_problem());
    uniform.initialize(G);
    Random same(3);
    for (Eigen::Index j = 0; j < G.cols(); ++j)
        CHECK(G(0, j) == same.uniform(0.0, 10.0));

    // A problem with no distribution of its own starts uniformly under `problem` too.
    const AnyProblem blind = BlindHalfLine{};
    Run fallback(blind, cartesian_for(blind), Termination{10, {}, {}, {}}, 3, {},
                 options_for(ConstraintRule::deb, Initialization::problem));
    CHECK_FALSE(fallback.initializes_from_problem());
}

TEST_CASE("run settings are parameters of every algorithm", "[constraints][parameters]") {
    const std::vector<ParameterSpec> specs = run_parameters(RunDefaults{});
    ComponentInfo info{"x", "", specs};
    const ParameterSet defaults = resolve_parameters(info, {}, ConfigLocation{"test", "x"});
    const RunSettings s = run_settings(defaults);
    CHECK(s.constraints.rule == ConstraintRule::deb);
    CHECK(s.initialization == Initialization::problem);
    CHECK_THROWS_WITH(
        resolve_parameters(info, {{"penalty_weight", -1.0}}, ConfigLocation{"file.yaml", "x"}),
        Catch::Contains("file.yaml") && Catch::Contains("penalty_weight"));
    CHECK_THROWS_WITH(resolve_parameters(info, {{"penalty_weight", std::nan("")}},
                                         ConfigLocation{"file.yaml", "x"}),
                      Catch::Contains("not a finite number"));
    CHECK_THROWS_WITH(resolve_parameters(info, {{"constraints", std::string("soft")}},
                                         ConfigLocation{"file.yaml", "x"}),
                      Catch::Contains("unknown value 'soft'") && Catch::Contains("deb"));
}
