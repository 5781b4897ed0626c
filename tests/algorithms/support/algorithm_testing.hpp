#pragma once
// Small problems and helpers for the optimizer tests. The problems are defined here, not taken
// from problems/, so these tests depend on nothing but the framework and algorithms/.

#include "starling/algorithms/register.hpp"
#include "starling/core/encodings/register.hpp"
#include "starling/core/plugin_loader.hpp"
#include "starling/core/registry.hpp"
#include "starling/core/solve.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <string>

namespace starling::testing {

// sum (x_i - c_i)^2 on [-5, 5]^D with the minimum (0) at c, off the box's centre by default.
struct ShiftedSphere {
    Bounds box;
    Vector centre;

    explicit ShiftedSphere(std::size_t dimension) : ShiftedSphere(dimension, Vector()) {}
    ShiftedSphere(std::size_t dimension, Vector c)
        : box(Bounds::uniform(dimension, -5.0, 5.0)), centre(std::move(c)) {
        if (centre.size() == 0) {
            centre.resize(Eigen::Index(dimension));
            for (Eigen::Index i = 0; i < centre.size(); ++i)
                centre[i] = -3.0 + 0.6 * double(i % 10);
        }
    }
    std::string name() const { return "shifted-sphere"; }
    std::size_t dimension() const { return box.size(); }
    const Bounds& bounds() const { return box; }
    double evaluate(std::span<const double> x) const {
        double s = 0.0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            const double d = x[i] - centre[Eigen::Index(i)];
            s += d * d;
        }
        return s;
    }
};

// +inf everywhere: every solution is infeasible.
struct InfiniteEverywhere {
    Bounds box;
    explicit InfiniteEverywhere(std::size_t dimension)
        : box(Bounds::uniform(dimension, -1.0, 1.0)) {}
    std::string name() const { return "infinite-everywhere"; }
    std::size_t dimension() const { return box.size(); }
    const Bounds& bounds() const { return box; }
    double evaluate(std::span<const double>) const {
        return std::numeric_limits<double>::infinity();
    }
};

// The shifted sphere, infeasible (+inf) wherever x_0 < 0: most of a random population is
// infeasible, the optimum (x_0 = 1) is not.
struct HalfInfeasibleSphere {
    ShiftedSphere sphere;
    explicit HalfInfeasibleSphere(std::size_t dimension) : sphere(dimension) {
        sphere.centre[0] = 1.0;
    }
    std::string name() const { return "half-infeasible-sphere"; }
    std::size_t dimension() const { return sphere.dimension(); }
    const Bounds& bounds() const { return sphere.bounds(); }
    double evaluate(std::span<const double> x) const {
        return x[0] < 0.0 ? std::numeric_limits<double>::infinity() : sphere.evaluate(x);
    }
};

// A toy path: `points` waypoints in [0, 10]^3 between a start and a goal; the cost is the
// polyline's length (minimum: the straight segment, |goal - start|). Has an anchor, so chained
// encodings build their anchored box from it.
struct ToyPath {
    std::size_t points = 4;
    Bounds box = Bounds::uniform(12, 0.0, 10.0);
    Vector start = Vector::Zero(3);
    Vector goal = (Vector(3) << 10.0, 8.0, 4.0).finished();

    std::string name() const { return "toy-path"; }
    std::size_t dimension() const { return box.size(); }
    const Bounds& bounds() const { return box; }
    std::optional<ChainAnchor> anchor() const { return ChainAnchor{start, goal, 3, ""}; }
    double straight_length() const { return (goal - start).norm(); }
    double evaluate(std::span<const double> x) const {
        double length = 0.0;
        Eigen::Vector3d previous = start;
        for (std::size_t p = 0; p <= points; ++p) {
            const Eigen::Vector3d next = p < points
                                             ? Eigen::Vector3d(x[3 * p], x[3 * p + 1], x[3 * p + 2])
                                             : Eigen::Vector3d(goal);
            length += (next - previous).norm();
            previous = next;
        }
        return length;
    }
};

// A throw-away optimizer registered next to the built-in ones, as a plugin's would be: the
// contract tests iterate over the registry, so they cover it (and any algorithm added later)
// without a list to edit. A (1+lambda) local search around the best point, with a step that
// shrinks on failure (fresh samples while nothing ranks), written against the Fitness interface.
struct ThrowAwayLocalSearch {
    std::size_t offspring = 10;
    std::string name() const { return "throw-away-local-search"; }
    void optimize(Run& run) const {
        const auto D = Eigen::Index(run.dimension());
        const auto L = Eigen::Index(offspring);
        const Bounds& box = run.bounds();
        Matrix G(D, L);
        run.initialize(G);
        std::vector<Fitness> f(offspring, Run::worst());
        run.evaluate(G, f);
        run.end_initialization();
        auto best = Eigen::Index(std::min_element(f.begin(), f.end()) - f.begin());
        Vector centre = G.col(best);
        Fitness centre_f = f[std::size_t(best)];
        double step = 0.25;
        while (!run.should_stop()) {
            if (!centre_f.informative()) {
                run.initialize(G);  // nothing to follow yet: sample afresh
            } else {
                for (Eigen::Index j = 0; j < L; ++j)
                    for (Eigen::Index d = 0; d < D; ++d)
                        G(d, j) = std::clamp(
                            centre[d] + step * box.width(std::size_t(d)) * run.random().normal(),
                            box.lower[d], box.upper[d]);
            }
            const std::size_t evaluated = run.evaluate(G, f);
            best = Eigen::Index(std::min_element(f.begin(), f.begin() + Eigen::Index(evaluated)) -
                                f.begin());
            if (evaluated > 0 && f[std::size_t(best)] < centre_f) {
                centre = G.col(best);
                centre_f = f[std::size_t(best)];
            } else {
                step = std::max(step * 0.85, 1e-9);
            }
            run.end_iteration();
        }
    }
};

// The built-in algorithms, the throw-away one, and the algorithms of every plugin in the
// directories STARLING_PLUGIN_PATH names: the contract tests run over all of them, e.g.
//   STARLING_PLUGIN_PATH=build/release/lib/starling/plugins build/release/bin/algorithms_tests
inline Registry make_test_registry() {
    Registry registry;
    encodings::register_components(registry);
    algorithms::register_components(registry);
    registry.set_origin("tests/algorithms (a throw-away algorithm)");
    registry.add(AlgorithmEntry{
        {"throw-away-local-search", "(1+lambda) local search, registered by the tests", {}},
        "cartesian",
        "the tests",
        [](const ParameterSet&, const Registry&) { return AnyOptimizer(ThrowAwayLocalSearch{}); }});
    for (const std::filesystem::path& directory : plugin_path_from_environment())
        for (const std::filesystem::path& file : plugin_files_in(directory))
            load_plugin(file, registry);
    return registry;
}

inline const Registry& test_registry() {
    static const Registry registry = make_test_registry();
    return registry;
}

using Overrides = std::map<std::string, ParameterValue>;

// Every algorithm the test registry holds, in name order.
inline std::vector<std::string> registered_algorithms(const Registry& registry = test_registry()) {
    std::vector<std::string> names;
    for (const auto& [name, entry] : registry.algorithms())
        names.push_back(name);
    return names;
}

inline AnyOptimizer make_algorithm(const std::string& name, const Overrides& overrides = {},
                                   const Registry& registry = test_registry()) {
    const AlgorithmEntry& entry = registry.algorithm(name);
    return entry.make(resolve_parameters(entry.info, overrides, ConfigLocation{"test", name}),
                      registry);
}

inline Termination evaluations(std::uint64_t n) {
    return Termination{n, {}, {}, {}};
}
inline Termination iterations(std::uint64_t n) {
    return Termination{{}, n, {}, {}};
}

// One run with bounds checking on: an optimizer that asks for a genotype outside the box makes
// Run::evaluate throw, and the test fails.
inline RunResult run_checked(const AnyProblem& problem, const AnyOptimizer& optimizer,
                             const Termination& termination, std::uint64_t seed,
                             const std::string& encoding = "cartesian",
                             const Registry& registry = test_registry()) {
    const AnyEncoding e = make_encoding(registry, encoding, problem);
    return solve(problem, e, optimizer, termination, seed, {}, RunOptions{.check_bounds = true});
}

}  // namespace starling::testing
