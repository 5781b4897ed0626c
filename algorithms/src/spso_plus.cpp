#include "starling/algorithms/spso_plus.hpp"

#include "detail/population.hpp"
#include "detail/run_length.hpp"

#include "starling/core/registry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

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

namespace {

// One run's swarm: the particles, their personal bests, the sub-swarms' and the global best,
// and the mechanisms that act on them. Each member function is one step of the loop in
// SpsoPlus::optimize_with_report; they draw their random numbers in the order the loop calls
// them.
class Swarm {
  public:
    Swarm(Run& run, const SpsoPlus::Settings& settings, SpsoPlus::Report& report);

    // Evaluates the initial population (and its opposite, with opposition) and takes the
    // personal and global bests from it.
    void initialize();
    // Moves every particle once and evaluates it, updating the bests as it goes (asynchronous).
    void move_and_evaluate();
    // A (1+1)-ES with the 1/5th success rule on the global best.
    void local_search();
    // Everything afresh but the global best's particle (or into an archive).
    void restart();
    // The inertia for the next iteration, and the merge of the sub-swarms when it is due.
    void next_inertia_and_merge();
    const Fitness& global_best() const { return global_f_; }
    // The run's answer: the global best, or the archive's when a restart left a better one.
    Fitness best_ever() const { return archive_f_ < global_f_ ? archive_f_ : global_f_; }

  private:
    // Evaluates through the run, counting the evaluations in `counter`.
    template <class Evaluate>
    void count(std::uint64_t& counter, Evaluate&& evaluate) {
        const std::uint64_t before = run_.evaluations();
        evaluate();
        counter += run_.evaluations() - before;
    }
    void keep_best_of_opposites();
    void recompute_swarm_bests();
    Eigen::Index neighbourhood_best(Eigen::Index i) const;
    double segment_fraction() const;
    void move(Eigen::Index i);
    // A particle's new personal best: also its sub-swarm's and the global one if better.
    void improve(Eigen::Index i, const Fitness& fi);

    Run& run_;
    const SpsoPlus::Settings& settings_;
    SpsoPlus::Report& report_;
    const Eigen::Index D_, M_, K_;  // dimension, particles, sub-swarms (at most one per particle)
    const Bounds& box_;
    Random& rng_;
    const Vector range_, vmax_;
    const Eigen::Index grid_;  // the von Neumann grid's row length
    Matrix X_, V_;
    std::vector<Fitness> f_;
    Matrix P_;  // personal bests
    std::vector<Fitness> pf_;
    Eigen::Index owner_ = 0;  // the particle that holds the global best
    Vector global_;
    Fitness global_f_;
    Matrix S_;  // each sub-swarm's best, until the merge
    std::vector<Fitness> sf_;
    bool merged_;
    std::optional<detail::RunLength> length_;  // from the end of the initial population
    double segment_start_ = 0.0;               // run fraction at the last restart
    double w_;
    double step_;  // the local search's step
    Vector candidate_;
    Matrix fresh_;
    Vector archive_;  // the best of the swarms that restarts have left behind
    Fitness archive_f_ = Run::worst();
};

Swarm::Swarm(Run& run, const SpsoPlus::Settings& settings, SpsoPlus::Report& report)
    : run_(run),
      settings_(settings),
      report_(report),
      D_(Eigen::Index(run.dimension())),
      M_(Eigen::Index(settings.population)),
      K_(std::min(Eigen::Index(settings.swarms), M_)),
      box_(run.bounds()),
      rng_(run.random()),
      range_(box_.upper - box_.lower),
      vmax_(settings.velocity_fraction * range_),
      grid_(std::max<Eigen::Index>(1, Eigen::Index(std::lround(std::sqrt(double(M_)))))),
      X_(D_, M_),
      V_(Matrix::Zero(D_, M_)),
      f_(std::size_t(M_), Run::worst()),
      S_(D_, K_),
      sf_(std::size_t(K_), Run::worst()),
      merged_(K_ == 1),
      w_(settings.inertia),
      step_(settings.local_search_step),
      candidate_(D_),
      fresh_(D_, M_) {}

void Swarm::initialize() {
    run_.initialize(X_);
    count(report_.swarm_evaluations, [&] { run_.evaluate(X_, f_); });
    if (settings_.opposition) keep_best_of_opposites();
    P_ = X_;
    pf_ = f_;
    owner_ = detail::best_index(std::span<const Fitness>(pf_));
    global_ = P_.col(owner_);
    global_f_ = pf_[std::size_t(owner_)];
    archive_ = global_;
    recompute_swarm_bests();
    length_.emplace(run_, 100000);
}

void Swarm::keep_best_of_opposites() {
    Matrix O(D_, M_);
    for (Eigen::Index i = 0; i < M_; ++i)
        O.col(i) = box_.lower + box_.upper - X_.col(i);
    std::vector<Fitness> fo(std::size_t(M_), Run::worst());
    count(report_.swarm_evaluations, [&] { run_.evaluate(O, fo); });
    // The best M of the 2M: rank the union, ties by index (originals first).
    std::vector<Fitness> all(f_);
    all.insert(all.end(), fo.begin(), fo.end());
    std::vector<std::size_t> order;
    detail::rank_by_fitness(std::span<const Fitness>(all), order);
    Matrix chosen(D_, M_);
    std::vector<Fitness> chosen_f(static_cast<std::size_t>(M_), Run::worst());
    for (Eigen::Index i = 0; i < M_; ++i) {
        const std::size_t k = order[std::size_t(i)];
        chosen.col(i) = k < std::size_t(M_) ? X_.col(Eigen::Index(k)) : O.col(Eigen::Index(k) - M_);
        chosen_f[std::size_t(i)] = all[k];
    }
    X_ = std::move(chosen);
    f_ = std::move(chosen_f);
}

void Swarm::recompute_swarm_bests() {
    std::fill(sf_.begin(), sf_.end(), Run::worst());
    for (Eigen::Index i = 0; i < M_; ++i) {
        const auto s = std::size_t(i % K_);
        if (sf_[s] == Run::worst() || pf_[std::size_t(i)] < sf_[s]) {
            sf_[s] = pf_[std::size_t(i)];
            S_.col(Eigen::Index(s)) = P_.col(i);
        }
    }
}

Eigen::Index Swarm::neighbourhood_best(Eigen::Index i) const {
    auto better = [&](Eigen::Index a, Eigen::Index b) {
        return pf_[std::size_t(b)] < pf_[std::size_t(a)] ? b : a;
    };
    Eigen::Index best = i;
    best = better(best, (i + M_ - 1) % M_);
    best = better(best, (i + 1) % M_);
    if (settings_.topology == SpsoPlus::Topology::von_neumann) {
        best = better(best, (i + M_ - grid_ % M_) % M_);
        best = better(best, (i + grid_) % M_);
    }
    return best;
}

double Swarm::segment_fraction() const {
    const double f_run = length_->fraction(run_);
    return segment_start_ < 1.0
               ? std::clamp((f_run - segment_start_) / (1.0 - segment_start_), 0.0, 1.0)
               : 1.0;
}

void Swarm::next_inertia_and_merge() {
    if (settings_.inertia_schedule == SpsoPlus::Inertia::damped)
        w_ *= settings_.inertia_damping;
    else
        w_ = settings_.inertia + (settings_.inertia_end - settings_.inertia) * segment_fraction();
    if (!merged_ && segment_fraction() >= settings_.merge_at) merged_ = true;
}

void Swarm::move(Eigen::Index i) {
    const bool global_topology = settings_.topology == SpsoPlus::Topology::global;
    const Eigen::Index n = global_topology ? Eigen::Index(-1) : neighbourhood_best(i);
    for (Eigen::Index d = 0; d < D_; ++d) {
        const double r1 = rng_.uniform();
        const double r2 = rng_.uniform();
        const double social = global_topology ? (merged_ ? global_[d] : S_(d, i % K_)) : P_(d, n);
        double v = w_ * V_(d, i) + settings_.c1 * r1 * (P_(d, i) - X_(d, i)) +
                   settings_.c2 * r2 * (social - X_(d, i));
        v = std::clamp(v, -vmax_[d], vmax_[d]);
        double x = X_(d, i) + v;
        if (x < box_.lower[d] || x > box_.upper[d]) {
            v = -v;  // velocity mirroring, as pso
            x = std::clamp(x, box_.lower[d], box_.upper[d]);
        }
        V_(d, i) = v;
        X_(d, i) = x;
    }
}

void Swarm::improve(Eigen::Index i, const Fitness& fi) {
    pf_[std::size_t(i)] = fi;
    P_.col(i) = X_.col(i);
    const auto s = std::size_t(i % K_);
    if (fi < sf_[s]) {
        sf_[s] = fi;
        S_.col(Eigen::Index(s)) = X_.col(i);
    }
    if (fi < global_f_) {
        global_f_ = fi;
        global_ = X_.col(i);
        owner_ = i;
    }
}

void Swarm::move_and_evaluate() {
    for (Eigen::Index i = 0; i < M_ && run_.remaining_evaluations() > 0; ++i) {
        move(i);
        Fitness fi;
        count(report_.swarm_evaluations,
              [&] { fi = run_.evaluate_one(column(MatrixView(X_), i)); });
        if (fi < pf_[std::size_t(i)]) improve(i, fi);
    }
}

void Swarm::local_search() {
    if (!global_f_.informative()) return;  // nothing to climb: every solution so far ties at +inf
    const double up = std::exp(1.0 / 3.0), down = std::exp(-1.0 / 12.0);
    for (std::size_t k = 0; k < settings_.local_search_evaluations; ++k) {
        if (run_.remaining_evaluations() == 0) return;
        for (Eigen::Index d = 0; d < D_; ++d)
            candidate_[d] = std::clamp(global_[d] + step_ * range_[d] * rng_.normal(),
                                       box_.lower[d], box_.upper[d]);
        Fitness fc;
        count(report_.local_search_evaluations, [&] {
            fc = run_.evaluate_one(std::span<const double>(candidate_.data(), std::size_t(D_)));
        });
        if (fc < global_f_) {
            global_ = candidate_;
            global_f_ = fc;
            P_.col(owner_) = candidate_;
            pf_[std::size_t(owner_)] = fc;
            const auto s = std::size_t(owner_ % K_);
            if (fc < sf_[s]) {
                sf_[s] = fc;
                S_.col(Eigen::Index(s)) = candidate_;
            }
            ++report_.local_search_successes;
            step_ = std::min(step_ * up, 0.5);
        } else {
            step_ = std::max(step_ * down, 1e-12);
        }
    }
}

void Swarm::restart() {
    run_.initialize(fresh_);
    if (!settings_.restart_keeps_best) {
        if (global_f_ < archive_f_ || archive_f_ == Run::worst()) {
            archive_ = global_;
            archive_f_ = global_f_;
        }
        X_ = fresh_;
        V_.setZero();
        count(report_.swarm_evaluations, [&] { run_.evaluate(X_, f_); });
        P_ = X_;
        pf_ = f_;
        owner_ = detail::best_index(std::span<const Fitness>(pf_));
        global_ = P_.col(owner_);
        global_f_ = pf_[std::size_t(owner_)];
    } else {
        for (Eigen::Index i = 0; i < M_; ++i)
            if (i != owner_) X_.col(i) = fresh_.col(i);
        X_.col(owner_) = global_;
        V_.setZero();
        const Fitness kept = global_f_;
        count(report_.swarm_evaluations, [&] { run_.evaluate(X_, f_); });
        f_[std::size_t(owner_)] = kept;  // the same genotype re-evaluated: keep the verdict
        P_ = X_;
        pf_ = f_;
        const Eigen::Index g = detail::best_index(std::span<const Fitness>(pf_));
        if (pf_[std::size_t(g)] < global_f_) {
            owner_ = g;
            global_ = P_.col(g);
            global_f_ = pf_[std::size_t(g)];
        }
    }
    w_ = settings_.inertia;
    segment_start_ = length_->fraction(run_);
    recompute_swarm_bests();
    merged_ = K_ == 1;
    step_ = settings_.local_search_step;
    ++report_.restarts;
}

}  // namespace

SpsoPlus::Report SpsoPlus::optimize_with_report(Run& run) const {
    detail::require_coordinates(run, "spso-plus");
    Report report;
    Swarm swarm(run, settings_, report);
    swarm.initialize();
    run.end_initialization();

    Fitness reference = swarm.global_best();  // the stagnation test's reference
    std::size_t stagnant = 0;
    std::uint64_t iteration = 0;
    while (!run.should_stop()) {
        swarm.move_and_evaluate();
        ++iteration;
        if (settings_.local_search_every > 0 && iteration % settings_.local_search_every == 0)
            swarm.local_search();

        if (improved_enough(swarm.global_best(), reference, settings_.restart_tolerance)) {
            reference = swarm.global_best();
            stagnant = 0;
        } else {
            ++stagnant;
        }
        swarm.next_inertia_and_merge();
        if (settings_.restart_after > 0 && stagnant >= settings_.restart_after &&
            run.remaining_evaluations() >
                std::uint64_t(settings_.restart_after) * std::uint64_t(settings_.population)) {
            swarm.restart();
            reference = swarm.global_best();
            stagnant = 0;
        }
        run.end_iteration();
    }
    report.global_best = swarm.best_ever();
    return report;
}

}  // namespace starling::algorithms
