#include "starling/algorithms/spso_plus.hpp"

#include "detail/population.hpp"

#include "detail/run_length.hpp"
#include "starling/registry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace starling::algorithms {

namespace {

SpsoPlus::Topology parse_topology(const std::string& text) {
    if (text == "ring") return SpsoPlus::Topology::ring;
    if (text == "von-neumann") return SpsoPlus::Topology::von_neumann;
    return SpsoPlus::Topology::global;
}

// Did `now` improve on `reference` by more than the relative tolerance? Reaching a better tier
// (infeasible to feasible) or a first finite value always counts.
bool improved_enough(const Fitness& now, const Fitness& reference, double tolerance) {
    if (!(now < reference)) return false;
    if (now.tier != reference.tier || !reference.informative()) return true;
    return reference.value - now.value > tolerance * std::max(1.0, std::abs(reference.value));
}

}  // namespace

std::vector<ParameterSpec> SpsoPlus::parameters() {
    return {
        integer_parameter("population", 500, 2, 1e7, "number of particles (the paper: 500)"),
        real_parameter("w", 1.0, 0.0, 10.0, "initial inertia weight"),
        choice_parameter("inertia", "linear", {"damped", "linear"},
                         "inertia schedule: w times w_damping every iteration (the paper), or "
                         "linear from w to w_end over the run (restarted with the swarm)"),
        real_parameter("w_damping", 0.98, 0.0, 1.0,
                       "inertia = damped: inertia is multiplied by this every iteration"),
        real_parameter("w_end", 0.1, 0.0, 10.0, "inertia = linear: the final inertia"),
        real_parameter("c1", 1.5, 0.0, 10.0, "cognitive coefficient (pull to the personal best)"),
        real_parameter("c2", 1.5, 0.0, 10.0,
                       "social coefficient (pull to the neighbourhood's best)"),
        real_parameter("velocity_fraction", 0.5, 0.0, 1.0,
                       "velocity limit as a fraction of each genotype range"),
        choice_parameter("topology", "global", {"global", "ring", "von-neumann"},
                         "whose best a particle follows: the swarm's, its ring neighbours' "
                         "(i-1, i+1), or its von Neumann neighbours' (i-1, i+1, i-c, i+c, "
                         "c = round(sqrt(population)))"),
        integer_parameter("swarms", 2, 1, 1e6,
                          "multi-swarm: independent sub-swarms (particle i in swarm i mod swarms) "
                          "each following its own best until merge_at; 1 = one swarm"),
        real_parameter("merge_at", 0.7, 0.0, 1.0,
                       "the fraction of the run's length after which every particle follows "
                       "the global best"),
        boolean_parameter("opposition", false,
                          "opposition-based initialisation: evaluate the initial population and "
                          "its opposite, keep the best half (the extra evaluations count)"),
        integer_parameter("restart_after", 0, 0, 1e9,
                          "draw the swarm afresh (keeping the best: restart_keeps_best) after "
                          "this many iterations without improvement (0 = never)"),
        real_parameter("restart_tolerance", 1e-6, 0.0, 1.0,
                       "a relative improvement of the global best below this counts as none"),
        boolean_parameter("restart_keeps_best", true,
                          "on restart the global best stays in the swarm as a particle (true) "
                          "or only in an archive, out of the fresh swarm's sight (false)"),
        integer_parameter("local_search_every", 0, 0, 1e9,
                          "run a (1+1)-ES on the global best every this many iterations (0 = "
                          "never); its evaluations count in the budget"),
        integer_parameter("local_search_evaluations", 50, 1, 1e9,
                          "evaluations of each local search"),
        real_parameter("local_search_step", 0.01, 1e-12, 1.0,
                       "the local search's first step, a fraction of each genotype range"),
    };
}

SpsoPlus::SpsoPlus(Settings settings) : settings_(settings) {
    if (settings_.population < 2)
        throw Error("spso-plus: population must be at least 2 (got " +
                    std::to_string(settings_.population) + ")");
    if (settings_.swarms < 1) throw Error("spso-plus: swarms must be at least 1 (got 0)");
    if (settings_.swarms > 1 && settings_.topology != Topology::global)
        throw Error(
            "spso-plus: swarms > 1 needs topology: global (each sub-swarm follows its "
            "own best); got swarms " +
            std::to_string(settings_.swarms) + " with a neighbourhood topology");
}

SpsoPlus::Settings::Settings()
    : Settings(default_parameters({"spso-plus", "", SpsoPlus::parameters()})) {}

SpsoPlus::Settings::Settings(const ParameterSet& p)
    : population(std::size_t(p.integer("population"))),
      inertia(p.real("w")),
      inertia_damping(p.real("w_damping")),
      inertia_end(p.real("w_end")),
      c1(p.real("c1")),
      c2(p.real("c2")),
      velocity_fraction(p.real("velocity_fraction")),
      topology(parse_topology(p.text("topology"))),
      swarms(std::size_t(p.integer("swarms"))),
      merge_at(p.real("merge_at")),
      inertia_schedule(p.text("inertia") == "linear" ? Inertia::linear : Inertia::damped),
      opposition(p.boolean("opposition")),
      restart_after(std::size_t(p.integer("restart_after"))),
      restart_tolerance(p.real("restart_tolerance")),
      restart_keeps_best(p.boolean("restart_keeps_best")),
      local_search_every(std::size_t(p.integer("local_search_every"))),
      local_search_evaluations(std::size_t(p.integer("local_search_evaluations"))),
      local_search_step(p.real("local_search_step")) {}

SpsoPlus::Report SpsoPlus::optimize_with_report(Run& run) const {
    detail::require_coordinates(run, "spso-plus");
    const auto D = Eigen::Index(run.dimension());
    const auto M = Eigen::Index(settings_.population);
    const Bounds& box = run.bounds();
    Random& rng = run.random();
    const Vector range = box.upper - box.lower;
    const Vector vmax = settings_.velocity_fraction * range;
    Report report;

    auto count = [&](std::uint64_t& counter, auto&& evaluate) {
        const std::uint64_t before = run.evaluations();
        evaluate();
        counter += run.evaluations() - before;
    };

    // --- the initial population (and its opposite) ---
    Matrix X(D, M), V = Matrix::Zero(D, M);
    std::vector<Fitness> f(std::size_t(M), Run::worst());
    run.initialize(X);
    count(report.swarm_evaluations, [&] { run.evaluate(X, f); });
    if (settings_.opposition) {
        Matrix O(D, M);
        for (Eigen::Index i = 0; i < M; ++i)
            O.col(i) = box.lower + box.upper - X.col(i);
        std::vector<Fitness> fo(std::size_t(M), Run::worst());
        count(report.swarm_evaluations, [&] { run.evaluate(O, fo); });
        // The best M of the 2M: rank the union, ties by index (originals first).
        std::vector<Fitness> all(f);
        all.insert(all.end(), fo.begin(), fo.end());
        std::vector<std::size_t> order;
        detail::rank_by_fitness(std::span<const Fitness>(all), order);
        Matrix chosen(D, M);
        std::vector<Fitness> chosen_f(static_cast<std::size_t>(M), Run::worst());
        for (Eigen::Index i = 0; i < M; ++i) {
            const std::size_t k = order[std::size_t(i)];
            chosen.col(i) =
                k < std::size_t(M) ? X.col(Eigen::Index(k)) : O.col(Eigen::Index(k) - M);
            chosen_f[std::size_t(i)] = all[k];
        }
        X = std::move(chosen);
        f = std::move(chosen_f);
    }

    Matrix P = X;  // personal bests
    std::vector<Fitness> pf = f;
    Eigen::Index owner = detail::best_index(std::span<const Fitness>(pf));  // holds the global best
    Vector global = P.col(owner);
    Fitness global_f = pf[std::size_t(owner)];
    run.end_initialization();

    // --- sub-swarms: each one's best, until the merge ---
    const auto K = std::min(Eigen::Index(settings_.swarms), M);  // at most one per particle
    Matrix S(D, K);
    std::vector<Fitness> sf(std::size_t(K), Run::worst());
    bool merged = K == 1;
    auto recompute_swarm_bests = [&] {
        std::fill(sf.begin(), sf.end(), Run::worst());
        for (Eigen::Index i = 0; i < M; ++i) {
            const auto s = std::size_t(i % K);
            if (sf[s] == Run::worst() || pf[std::size_t(i)] < sf[s]) {
                sf[s] = pf[std::size_t(i)];
                S.col(Eigen::Index(s)) = P.col(i);
            }
        }
    };
    recompute_swarm_bests();

    // --- neighbourhoods ---
    const Eigen::Index grid =
        std::max<Eigen::Index>(1, Eigen::Index(std::lround(std::sqrt(double(M)))));
    auto neighbourhood_best = [&](Eigen::Index i) -> Eigen::Index {
        auto better = [&](Eigen::Index a, Eigen::Index b) {
            return pf[std::size_t(b)] < pf[std::size_t(a)] ? b : a;
        };
        Eigen::Index best = i;
        best = better(best, (i + M - 1) % M);
        best = better(best, (i + 1) % M);
        if (settings_.topology == Topology::von_neumann) {
            best = better(best, (i + M - grid % M) % M);
            best = better(best, (i + grid) % M);
        }
        return best;
    };

    // --- inertia schedule ---
    detail::RunLength length(run, 100000);
    double segment_start = 0.0;  // run fraction at the last restart
    double w = settings_.inertia;
    auto segment_fraction = [&] {
        const double f_run = length.fraction(run);
        return segment_start < 1.0
                   ? std::clamp((f_run - segment_start) / (1.0 - segment_start), 0.0, 1.0)
                   : 1.0;
    };
    auto next_inertia = [&] {
        if (settings_.inertia_schedule == Inertia::damped) {
            w *= settings_.inertia_damping;
            return;
        }
        w = settings_.inertia + (settings_.inertia_end - settings_.inertia) * segment_fraction();
    };

    // --- one particle's move ---
    auto move = [&](Eigen::Index i) {
        const bool global_topology = settings_.topology == Topology::global;
        const Eigen::Index n = global_topology ? Eigen::Index(-1) : neighbourhood_best(i);
        for (Eigen::Index d = 0; d < D; ++d) {
            const double r1 = rng.uniform();
            const double r2 = rng.uniform();
            const double social = global_topology ? (merged ? global[d] : S(d, i % K)) : P(d, n);
            double v = w * V(d, i) + settings_.c1 * r1 * (P(d, i) - X(d, i)) +
                       settings_.c2 * r2 * (social - X(d, i));
            v = std::clamp(v, -vmax[d], vmax[d]);
            double x = X(d, i) + v;
            if (x < box.lower[d] || x > box.upper[d]) {
                v = -v;  // velocity mirroring, as pso
                x = std::clamp(x, box.lower[d], box.upper[d]);
            }
            V(d, i) = v;
            X(d, i) = x;
        }
    };

    // --- the local search: a (1+1)-ES with the 1/5th success rule on the global best ---
    double step = settings_.local_search_step;
    Vector candidate(D);
    auto local_search = [&] {
        if (!global_f.informative())
            return;  // nothing to climb: every solution so far ties at +inf
        const double up = std::exp(1.0 / 3.0), down = std::exp(-1.0 / 12.0);
        for (std::size_t k = 0; k < settings_.local_search_evaluations; ++k) {
            if (run.remaining_evaluations() == 0) return;
            for (Eigen::Index d = 0; d < D; ++d)
                candidate[d] = std::clamp(global[d] + step * range[d] * rng.normal(), box.lower[d],
                                          box.upper[d]);
            Fitness fc;
            count(report.local_search_evaluations, [&] {
                fc = run.evaluate_one(std::span<const double>(candidate.data(), std::size_t(D)));
            });
            if (fc < global_f) {
                global = candidate;
                global_f = fc;
                P.col(owner) = candidate;
                pf[std::size_t(owner)] = fc;
                const auto s = std::size_t(owner % K);
                if (fc < sf[s]) {
                    sf[s] = fc;
                    S.col(Eigen::Index(s)) = candidate;
                }
                ++report.local_search_successes;
                step = std::min(step * up, 0.5);
            } else {
                step = std::max(step * down, 1e-12);
            }
        }
    };

    // --- re-diversification: everything afresh but the global best's particle ---
    Matrix fresh(D, M);
    Vector archive = global;  // the best of the swarms that restarts have left behind
    Fitness archive_f = Run::worst();
    auto restart = [&] {
        run.initialize(fresh);
        if (!settings_.restart_keeps_best) {
            if (global_f < archive_f || archive_f == Run::worst()) {
                archive = global;
                archive_f = global_f;
            }
            X = fresh;
            V.setZero();
            count(report.swarm_evaluations, [&] { run.evaluate(X, f); });
            P = X;
            pf = f;
            owner = detail::best_index(std::span<const Fitness>(pf));
            global = P.col(owner);
            global_f = pf[std::size_t(owner)];
        } else {
            for (Eigen::Index i = 0; i < M; ++i)
                if (i != owner) X.col(i) = fresh.col(i);
            X.col(owner) = global;
            V.setZero();
            const Fitness kept = global_f;
            count(report.swarm_evaluations, [&] { run.evaluate(X, f); });
            f[std::size_t(owner)] = kept;  // the same genotype re-evaluated: keep the verdict
            P = X;
            pf = f;
            const Eigen::Index g = detail::best_index(std::span<const Fitness>(pf));
            if (pf[std::size_t(g)] < global_f) {
                owner = g;
                global = P.col(g);
                global_f = pf[std::size_t(g)];
            }
        }
        w = settings_.inertia;
        segment_start = length.fraction(run);
        recompute_swarm_bests();
        merged = K == 1;
        step = settings_.local_search_step;
        ++report.restarts;
    };

    Fitness reference = global_f;  // the stagnation test's reference
    std::size_t stagnant = 0;
    std::uint64_t iteration = 0;
    while (!run.should_stop()) {
        for (Eigen::Index i = 0; i < M && run.remaining_evaluations() > 0; ++i) {
            move(i);
            Fitness fi;
            count(report.swarm_evaluations,
                  [&] { fi = run.evaluate_one(column(MatrixView(X), i)); });
            if (fi < pf[std::size_t(i)]) {
                pf[std::size_t(i)] = fi;
                P.col(i) = X.col(i);
                const auto s = std::size_t(i % K);
                if (fi < sf[s]) {
                    sf[s] = fi;
                    S.col(Eigen::Index(s)) = X.col(i);
                }
                if (fi < global_f) {
                    global_f = fi;
                    global = X.col(i);
                    owner = i;
                }
            }
        }
        ++iteration;
        if (settings_.local_search_every > 0 && iteration % settings_.local_search_every == 0)
            local_search();

        if (improved_enough(global_f, reference, settings_.restart_tolerance)) {
            reference = global_f;
            stagnant = 0;
        } else {
            ++stagnant;
        }
        next_inertia();
        if (!merged && segment_fraction() >= settings_.merge_at) merged = true;
        if (settings_.restart_after > 0 && stagnant >= settings_.restart_after &&
            run.remaining_evaluations() >
                std::uint64_t(settings_.restart_after) * std::uint64_t(M)) {
            restart();
            reference = global_f;
            stagnant = 0;
        }
        run.end_iteration();
    }
    report.global_best = archive_f < global_f ? archive_f : global_f;
    return report;
}

}  // namespace starling::algorithms
