#include "starling/algorithms/spso_plus.hpp"

#include "detail/periodic.hpp"
#include "detail/population.hpp"
#include "detail/run_length.hpp"

#include "starling/core/error.hpp"
#include "starling/core/registry.hpp"
#include "starling/core/vector_math.hpp"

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

// y mirrored at the faces of [0, 1] until it lies inside (a step past a face comes back in by
// as much as it went out), clamped against rounding.
double reflected_into_unit(double y) {
    const double folded = y - 2.0 * std::floor(y / 2.0);  // in [0, 2): one period of the mirror
    return std::clamp(folded <= 1.0 ? folded : 2.0 - folded, 0.0, 1.0);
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
        real_parameter("w_end", 0.2, 0.0, 10.0, "inertia = linear: the final inertia"),
        real_parameter("c1", 2.5, 0.0, 10.0,
                       "cognitive coefficient (pull to the personal best); with acceleration "
                       "time-varying its value at the start"),
        real_parameter("c2", 0.5, 0.0, 10.0,
                       "social coefficient (pull to the neighbourhood's best); with "
                       "acceleration time-varying its value at the start"),
        choice_parameter("acceleration", "time-varying", {"constant", "time-varying"},
                         "c1 and c2 constant, or linear from c1, c2 to c1_end, c2_end over the "
                         "swarm's share of the run (Ratnaweera et al. 2004: the cognitive pull "
                         "first, the social one later)"),
        real_parameter("c1_end", 0.5, 0.0, 10.0, "acceleration = time-varying: the final c1"),
        real_parameter("c2_end", 2.5, 0.0, 10.0, "acceleration = time-varying: the final c2"),
        real_parameter("velocity_fraction", 0.5, 0.0, 1.0,
                       "velocity limit as a fraction of each genotype range"),
        choice_parameter("topology", "global", {"global", "ring", "von-neumann"},
                         "whose best a particle follows: the swarm's, its ring neighbours' "
                         "(i-1, i+1), or its von Neumann neighbours' (i-1, i+1, i-c, i+c, "
                         "c = round(sqrt(population)))"),
        integer_parameter("swarms", 5, 1, 1e6,
                          "multi-swarm: independent sub-swarms (particle i in swarm i mod swarms) "
                          "each following its own best until merge_at; 1 = one swarm"),
        real_parameter("merge_at", 0.8, 0.0, 1.0,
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
        integer_parameter("population_end", 50, 0, 1e7,
                          "linear population size reduction: the swarm shrinks from population "
                          "to this many particles over its share of the run, the worst personal "
                          "bests going first (0, or not below population: it keeps its size)"),
        real_parameter("polish", 0.05, 0.0, 0.9,
                       "the final fraction of the run's length spent on a (1+1)-CMA-ES from the "
                       "global best instead of the swarm (0 = never); the swarm's schedules "
                       "then run over the rest"),
        real_parameter("polish_step", 0.001, 1e-9, 1.0,
                       "the polish's first step size, a fraction of each range of polish_space"),
        choice_parameter("polish_space", "genotype", {"genotype", "decision"},
                         "where the polish searches: in the encoding's coordinates (genotype), "
                         "or in the problem's (decision: each candidate reflected into the "
                         "problem's box and encoded back; needs an encoding with encode())"),
    };
}

SpsoPlus::SpsoPlus(Settings settings) : settings_(settings) {
    if (settings_.population < 2)
        throw Error("spso-plus: population must be at least 2 (got " +
                    std::to_string(settings_.population) + ")");
    if (settings_.swarms < 1) throw Error("spso-plus: swarms must be at least 1 (got 0)");
    if (settings_.population_end == 1)
        throw Error(
            "spso-plus: population_end must be 0 (no reduction) or at least 2 particles (got 1)");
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
      time_varying_acceleration(p.text("acceleration") == "time-varying"),
      c1_end(p.real("c1_end")),
      c2_end(p.real("c2_end")),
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
      local_search_step(p.real("local_search_step")),
      population_end(std::size_t(p.integer("population_end"))),
      polish(p.real("polish")),
      polish_step(p.real("polish_step")),
      polish_space(p.text("polish_space") == "decision" ? PolishSpace::decision
                                                        : PolishSpace::genotype) {}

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
    // Has the swarm's share of the run ended, so that the polish takes over (for good)?
    bool polishing();
    // One iteration's worth (a population's number of evaluations) of the polish.
    void polish_iteration();
    // Removes particles down to the population schedule's size for this point of the run.
    void shrink();
    // The inertia for the next iteration, and the merge of the sub-swarms when it is due.
    void next_inertia_and_merge();
    const Fitness& global_best() const { return global_f_; }
    Eigen::Index active() const { return active_; }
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
    double swarm_fraction() const;
    double segment_fraction() const;
    void begin_polish();
    // The candidate's genotype from the polish's coordinates (each range of the polish's space
    // scaled to 1; in the decision space, encoded back).
    void polish_candidate();
    void update_polish_shape(bool success);
    void remove_particle(Eigen::Index i);
    void move(Eigen::Index i);
    // A particle's new personal best: also its sub-swarm's and the global one if better.
    void improve(Eigen::Index i, const Fitness& fi);

    Run& run_;
    const SpsoPlus::Settings& settings_;
    SpsoPlus::Report& report_;
    const Eigen::Index D_, M_, K_;  // dimension, particles, sub-swarms (at most one per particle)
    Eigen::Index active_;           // the particles still in the swarm (population_end)
    std::vector<Eigen::Index> swarm_of_;  // each particle's sub-swarm
    std::vector<Eigen::Index> members_;   // how many active particles each sub-swarm has
    const Bounds& box_;
    Random& rng_;
    const Vector range_, vmax_;
    // The coordinates the encoding declares periodic (one turn of an angle: the period is the
    // range): they wrap round instead of being mirrored at the box's edges, and a particle is
    // pulled towards a best the short way round.
    std::vector<char> periodic_;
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
    double c1_, c2_;  // the acceleration coefficients of this iteration
    double step_;     // the local search's step
    Vector candidate_;
    Matrix fresh_;
    Vector archive_;  // the best of the swarms that restarts have left behind
    Fitness archive_f_ = Run::worst();
    // The polish: a (1+1)-CMA-ES (Igel, Suttorp & Hansen 2006) with the covariance held as a
    // Cholesky factor A and its inverse (Suttorp, Hansen & Igel 2009), so each step is O(n^2)
    // without a decomposition. Coordinates are scaled to the unit box of the polish's space: the
    // genotype box (n = D), or the problem's box (polish_space: decision, n = its dimension).
    const bool polish_in_decision_;
    const Eigen::Index polish_n_;
    Vector polish_lower_, polish_range_;
    Vector decision_;  // polish_space decision: the candidate in the problem's
                       // coordinates, before it is encoded into candidate_
    bool polishing_ = false;
    Vector polish_x_;  // the parent, scaled
    double sigma_ = 0.0;
    double success_rate_ = 0.0;
    Matrix shape_, shape_inverse_;  // A and A^-1, C = A A^T
    Vector path_;                   // the evolution path p_c
    Vector z_, step_shape_, polish_y_, w_shape_;
    Eigen::RowVectorXd row_;
};

Swarm::Swarm(Run& run, const SpsoPlus::Settings& settings, SpsoPlus::Report& report)
    : run_(run),
      settings_(settings),
      report_(report),
      D_(Eigen::Index(run.dimension())),
      M_(Eigen::Index(settings.population)),
      K_(std::min(Eigen::Index(settings.swarms), M_)),
      active_(M_),
      swarm_of_(std::size_t(M_)),
      members_(std::size_t(K_), 0),
      box_(run.bounds()),
      rng_(run.random()),
      range_(box_.upper - box_.lower),
      vmax_(settings.velocity_fraction * range_),
      periodic_(std::size_t(D_), 0),
      X_(D_, M_),
      V_(Matrix::Zero(D_, M_)),
      f_(std::size_t(M_), Run::worst()),
      S_(D_, K_),
      sf_(std::size_t(K_), Run::worst()),
      merged_(K_ == 1),
      w_(settings.inertia),
      c1_(settings.c1),
      c2_(settings.c2),
      step_(settings.local_search_step),
      candidate_(D_),
      fresh_(D_, M_),
      polish_in_decision_(settings.polish_space == SpsoPlus::PolishSpace::decision),
      polish_n_(polish_in_decision_ ? Eigen::Index(run.problem().dimension()) : D_),
      polish_x_(polish_n_),
      shape_(polish_n_, polish_n_),
      shape_inverse_(polish_n_, polish_n_),
      path_(polish_n_),
      z_(polish_n_),
      step_shape_(polish_n_),
      polish_y_(polish_n_),
      w_shape_(polish_n_),
      row_(polish_n_) {
    for (Eigen::Index i = 0; i < M_; ++i) {
        swarm_of_[std::size_t(i)] = i % K_;
        ++members_[std::size_t(i % K_)];
    }
    periodic_ = detail::periodic_flags(periodic_.size(), run.encoding().periodic_coordinates());
    if (polish_in_decision_) {
        const AnyEncoding& encoding = run.encoding();
        if (!encoding.can_encode())
            throw ConfigError(ConfigLocation{"", "polish_space"},
                              "spso-plus: polish_space: decision encodes the polish's candidates "
                              "back into genotypes, and encoding '" +
                                  encoding.name() +
                                  "' has no encode(); use polish_space: genotype");
        const Bounds& decision_box = run.problem().bounds();
        polish_lower_ = decision_box.lower;
        polish_range_ = decision_box.upper - decision_box.lower;
        if (!polish_range_.allFinite() || (polish_range_.array() <= 0.0).any())
            throw ConfigError(ConfigLocation{"", "polish_space"},
                              "spso-plus: polish_space: decision scales the problem's box to 1, "
                              "and problem '" +
                                  run.problem().name() +
                                  "' has an unbounded or empty range; use polish_space: genotype");
        decision_.resize(polish_n_);
    } else {
        polish_lower_ = box_.lower;
        polish_range_ = range_;
    }
}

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
    for (Eigen::Index i = 0; i < active_; ++i) {
        const auto s = std::size_t(swarm_of_[std::size_t(i)]);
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
    const Eigen::Index m = active_;
    best = better(best, (i + m - 1) % m);
    best = better(best, (i + 1) % m);
    if (settings_.topology == SpsoPlus::Topology::von_neumann) {
        const Eigen::Index grid =
            std::max<Eigen::Index>(1, Eigen::Index(std::lround(std::sqrt(double(m)))));
        best = better(best, (i + m - grid % m) % m);
        best = better(best, (i + grid) % m);
    }
    return best;
}

// The run's fraction, stretched so that the swarm's share (all but the polish) runs from 0 to 1.
double Swarm::swarm_fraction() const {
    const double f_run = length_->fraction(run_);
    return settings_.polish > 0.0 ? std::min(1.0, f_run / (1.0 - settings_.polish)) : f_run;
}

double Swarm::segment_fraction() const {
    const double f_run = swarm_fraction();
    return segment_start_ < 1.0
               ? std::clamp((f_run - segment_start_) / (1.0 - segment_start_), 0.0, 1.0)
               : 1.0;
}

void Swarm::next_inertia_and_merge() {
    if (settings_.inertia_schedule == SpsoPlus::Inertia::damped)
        w_ *= settings_.inertia_damping;
    else
        w_ = settings_.inertia + (settings_.inertia_end - settings_.inertia) * segment_fraction();
    if (settings_.time_varying_acceleration) {
        const double t = segment_fraction();
        c1_ = settings_.c1 + (settings_.c1_end - settings_.c1) * t;
        c2_ = settings_.c2 + (settings_.c2_end - settings_.c2) * t;
    }
    if (!merged_ && segment_fraction() >= settings_.merge_at) merged_ = true;
}

void Swarm::move(Eigen::Index i) {
    const bool global_topology = settings_.topology == SpsoPlus::Topology::global;
    const Eigen::Index n = global_topology ? Eigen::Index(-1) : neighbourhood_best(i);
    for (Eigen::Index d = 0; d < D_; ++d) {
        const double r1 = rng_.uniform();
        const double r2 = rng_.uniform();
        const double social =
            global_topology ? (merged_ ? global_[d] : S_(d, swarm_of_[std::size_t(i)])) : P_(d, n);
        if (periodic_[std::size_t(d)]) {
            const double period = range_[d];
            double v = w_ * V_(d, i) + c1_ * r1 * detail::around(P_(d, i) - X_(d, i), period) +
                       c2_ * r2 * detail::around(social - X_(d, i), period);
            v = std::clamp(v, -vmax_[d], vmax_[d]);
            V_(d, i) = v;
            X_(d, i) = detail::wrapped(X_(d, i) + v, box_.lower[d], period);
            continue;
        }
        double v =
            w_ * V_(d, i) + c1_ * r1 * (P_(d, i) - X_(d, i)) + c2_ * r2 * (social - X_(d, i));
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
    const auto s = std::size_t(swarm_of_[std::size_t(i)]);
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
    for (Eigen::Index i = 0; i < active_ && run_.remaining_evaluations() > 0; ++i) {
        move(i);
        Fitness fi;
        count(report_.swarm_evaluations,
              [&] { fi = run_.evaluate_one(column(MatrixView(X_), i)); });
        if (fi < pf_[std::size_t(i)]) improve(i, fi);
    }
}

void Swarm::local_search() {
    if (!global_f_.informative()) return;  // nothing to climb: every solution so far ties at +inf
    const double up = vector_math::exp(1.0 / 3.0), down = vector_math::exp(-1.0 / 12.0);
    for (std::size_t k = 0; k < settings_.local_search_evaluations; ++k) {
        if (run_.remaining_evaluations() == 0) return;
        for (Eigen::Index d = 0; d < D_; ++d) {
            const double x = global_[d] + step_ * range_[d] * rng_.normal();
            candidate_[d] = periodic_[std::size_t(d)] ? detail::wrapped(x, box_.lower[d], range_[d])
                                                      : std::clamp(x, box_.lower[d], box_.upper[d]);
        }
        Fitness fc;
        count(report_.local_search_evaluations, [&] {
            fc = run_.evaluate_one(std::span<const double>(candidate_.data(), std::size_t(D_)));
        });
        if (fc < global_f_) {
            global_ = candidate_;
            global_f_ = fc;
            P_.col(owner_) = candidate_;
            pf_[std::size_t(owner_)] = fc;
            const auto s = std::size_t(swarm_of_[std::size_t(owner_)]);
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
    // Only the particles still in the swarm are drawn afresh (population_end shrinks it).
    const Eigen::Index m = active_;
    auto fresh = fresh_.leftCols(m);
    auto X = X_.leftCols(m);
    const std::span<Fitness> f(f_.data(), std::size_t(m));
    run_.initialize(fresh);
    if (!settings_.restart_keeps_best) {
        if (global_f_ < archive_f_ || archive_f_ == Run::worst()) {
            archive_ = global_;
            archive_f_ = global_f_;
        }
        X = fresh;
        V_.setZero();
        count(report_.swarm_evaluations, [&] { run_.evaluate(X, f); });
        owner_ = detail::best_index(std::span<const Fitness>(f));
        global_ = X_.col(owner_);
        global_f_ = f_[std::size_t(owner_)];
    } else {
        for (Eigen::Index i = 0; i < m; ++i)
            if (i != owner_) X.col(i) = fresh.col(i);
        X.col(owner_) = global_;
        V_.setZero();
        const Fitness kept = global_f_;
        count(report_.swarm_evaluations, [&] { run_.evaluate(X, f); });
        f_[std::size_t(owner_)] = kept;  // the same genotype re-evaluated: keep the verdict
        const Eigen::Index g = detail::best_index(std::span<const Fitness>(f));
        if (f_[std::size_t(g)] < global_f_) {
            owner_ = g;
            global_ = X_.col(g);
            global_f_ = f_[std::size_t(g)];
        }
    }
    P_.leftCols(m) = X;
    std::copy(f.begin(), f.end(), pf_.begin());
    w_ = settings_.inertia;
    c1_ = settings_.c1;
    c2_ = settings_.c2;
    segment_start_ = swarm_fraction();
    recompute_swarm_bests();
    merged_ = K_ == 1;
    step_ = settings_.local_search_step;
    ++report_.restarts;
}

// Linear population size reduction (as L-SHADE's, Tanabe & Fukunaga 2014): the swarm shrinks
// from population to population_end over its share of the run, so the late, refining
// iterations are more and cheaper. The particle with the worst personal best goes: until the
// merge from the largest sub-swarm (so every sub-swarm keeps searching its own basin until the
// bests are compared), then from the whole swarm. The global best's particle is skipped by name:
// when every personal best ties (all infeasible) it could otherwise be the one picked.
void Swarm::shrink() {
    if (settings_.population_end == 0 || settings_.population_end >= settings_.population) return;
    const double target =
        double(M_) + (double(settings_.population_end) - double(M_)) * swarm_fraction();
    const auto wanted = std::max<Eigen::Index>(Eigen::Index(std::lround(target)), 2);
    while (active_ > wanted) {
        Eigen::Index from = -1;  // the sub-swarm to take from; -1: any
        if (!merged_) {
            from = 0;
            for (Eigen::Index s = 1; s < K_; ++s)
                if (members_[std::size_t(s)] > members_[std::size_t(from)]) from = s;
        }
        Eigen::Index worst = -1;
        for (Eigen::Index i = 0; i < active_; ++i) {
            if (i == owner_ || (from >= 0 && swarm_of_[std::size_t(i)] != from)) continue;
            if (worst < 0 || pf_[std::size_t(worst)] < pf_[std::size_t(i)]) worst = i;
        }
        if (worst < 0) return;
        remove_particle(worst);
    }
}

// Moves the last active particle into slot i (so the active ones stay the first columns).
void Swarm::remove_particle(Eigen::Index i) {
    --members_[std::size_t(swarm_of_[std::size_t(i)])];
    const Eigen::Index last = active_ - 1;
    if (i != last) {
        X_.col(i) = X_.col(last);
        V_.col(i) = V_.col(last);
        P_.col(i) = P_.col(last);
        f_[std::size_t(i)] = f_[std::size_t(last)];
        pf_[std::size_t(i)] = pf_[std::size_t(last)];
        swarm_of_[std::size_t(i)] = swarm_of_[std::size_t(last)];
        if (owner_ == last) owner_ = i;
    }
    --active_;
    ++report_.removed_particles;
}

bool Swarm::polishing() {
    // Nothing to polish while every solution so far ties at +inf: the swarm goes on searching.
    if (!polishing_ && settings_.polish > 0.0 &&
        length_->fraction(run_) >= 1.0 - settings_.polish && global_f_.informative())
        begin_polish();
    return polishing_;
}

void Swarm::begin_polish() {
    polishing_ = true;
    if (polish_in_decision_) {
        run_.encoding().decode(std::span<const double>(global_.data(), std::size_t(D_)),
                               std::span<double>(decision_.data(), std::size_t(polish_n_)));
        polish_x_ = ((decision_ - polish_lower_).array() / polish_range_.array())
                        .cwiseMax(0.0)
                        .cwiseMin(1.0)
                        .matrix();
    } else {
        polish_x_ = ((global_ - box_.lower).array() / range_.array()).matrix();
    }
    sigma_ = settings_.polish_step;
    success_rate_ = 2.0 / 11.0;  // the target rate
    shape_.setIdentity();
    shape_inverse_.setIdentity();
    path_.setZero();
}

void Swarm::polish_candidate() {
    for (Eigen::Index d = 0; d < polish_n_; ++d)
        z_[d] = rng_.normal();
    step_shape_.noalias() = shape_ * z_;
    // In the genotype the candidate is the genotype; in the decision space it is encoded into it.
    Vector& point = polish_in_decision_ ? decision_ : candidate_;
    for (Eigen::Index d = 0; d < polish_n_; ++d) {
        const double y = polish_x_[d] + sigma_ * step_shape_[d];
        if (polish_in_decision_) {
            // Reflected, not clamped, so that a candidate past a face is not on it; and the step
            // the shape learns from is the one taken. Learning from A z while the faces turn
            // the steps aside collapses the covariance across a face that the search runs along
            // (a rotated ellipsoid's valley meeting the box): 1 or 2 runs in 10 stalled there.
            polish_y_[d] = reflected_into_unit(y);
            if (polish_y_[d] != y) step_shape_[d] = (polish_y_[d] - polish_x_[d]) / sigma_;
        } else {
            polish_y_[d] =
                periodic_[std::size_t(d)] ? detail::wrapped(y, 0.0, 1.0) : std::clamp(y, 0.0, 1.0);
        }
        point[d] = polish_lower_[d] + polish_range_[d] * polish_y_[d];
    }
    if (polish_in_decision_)
        run_.encoding().encode(std::span<const double>(decision_.data(), std::size_t(polish_n_)),
                               std::span<double>(candidate_.data(), std::size_t(D_)));
}

// The step-size rule and, after a success, the rank-one update of C = A A^T along the evolution
// path, with the constants of Igel et al. (2006) for dimension D.
void Swarm::update_polish_shape(bool success) {
    const double n = double(polish_n_);
    const double damping = 1.0 + n / 2.0, target = 2.0 / 11.0, rate_learning = 1.0 / 12.0;
    const double path_learning = 2.0 / (n + 2.0), covariance_learning = 2.0 / (n * n + 6.0);
    const double threshold = 0.44;
    success_rate_ = (1.0 - rate_learning) * success_rate_ + rate_learning * (success ? 1.0 : 0.0);
    sigma_ *= vector_math::exp((success_rate_ - target) / (damping * (1.0 - target)));
    sigma_ = std::clamp(sigma_, 1e-12, 1.0);
    if (!success) return;
    double alpha = 1.0 - covariance_learning;
    if (success_rate_ < threshold) {
        path_ = (1.0 - path_learning) * path_ +
                std::sqrt(path_learning * (2.0 - path_learning)) * step_shape_;
    } else {
        path_ *= 1.0 - path_learning;
        alpha += covariance_learning * path_learning * (2.0 - path_learning);
    }
    // C' = alpha C + beta p p^T with w = A^-1 p.
    const double beta = covariance_learning;
    w_shape_.noalias() = shape_inverse_ * path_;
    const double w2 = w_shape_.squaredNorm();
    const double a = std::sqrt(alpha);
    if (!(w2 > 0.0)) {
        shape_ *= a;
        shape_inverse_ /= a;
        return;
    }
    const double root = std::sqrt(1.0 + beta / alpha * w2);
    row_.noalias() = w_shape_.transpose() * shape_inverse_;
    shape_ *= a;
    shape_.noalias() += (a / w2 * (root - 1.0)) * path_ * w_shape_.transpose();
    shape_inverse_ /= a;
    shape_inverse_.noalias() -= (1.0 / (a * w2) * (1.0 - 1.0 / root)) * w_shape_ * row_;
}

void Swarm::polish_iteration() {
    for (Eigen::Index k = 0; k < active_ && run_.remaining_evaluations() > 0; ++k) {
        polish_candidate();
        Fitness fc;
        count(report_.polish_evaluations, [&] {
            fc = run_.evaluate_one(std::span<const double>(candidate_.data(), std::size_t(D_)));
        });
        const bool success = !(global_f_ < fc);  // ties move on (plateaus), as in the ES
        if (success) {
            if (fc < global_f_) ++report_.polish_successes;
            polish_x_ = polish_y_;
            global_ = candidate_;
            global_f_ = fc;
        }
        update_polish_shape(success);
    }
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
        if (swarm.polishing()) {
            swarm.polish_iteration();
            run.end_iteration();
            continue;
        }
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
        swarm.shrink();
        if (settings_.restart_after > 0 && stagnant >= settings_.restart_after &&
            run.remaining_evaluations() >
                std::uint64_t(settings_.restart_after) * std::uint64_t(swarm.active())) {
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
