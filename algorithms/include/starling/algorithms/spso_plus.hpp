#pragma once
// spso-plus: the paper's PSO loop (inertia, c1, c2, velocity limit, velocity mirroring,
// asynchronous update; pso.hpp) with mechanisms against the premature convergence the paper
// names in its section 5.5. Each mechanism is one parameter, so an ablation switches it off; with
// every mechanism off (swarms 1, topology global, inertia damped, acceleration constant,
// population_end 0, polish 0, opposition off, restart_after 0, local_search_every 0) it moves
// the swarm like `pso` does, though it draws its random numbers
// in its own order (the same seed does not give the same numbers as `spso`).
//
//   topology            global | ring | von-neumann: the social attractor of a particle is the
//                       best personal best among its neighbours (a ring of radius 1, or the 4
//                       neighbours on a wrapped grid) instead of the swarm's best.
//   swarms              multi-swarm: the particles form this many sub-swarms (particle i in
//                       swarm i mod swarms; at most one swarm per particle), each following its
//                       own best, until the fraction
//                       merge_at of the run's length; then all follow the global best. With a
//                       ring or von Neumann topology the neighbourhood stays within the sub-swarm's
//                       index order and this only sets when the global best takes over. 1 = off.
//   inertia             damped (w times w_damping every iteration, the paper) | linear (from w to
//                       w_end over the swarm's share of the run).
//   acceleration        constant | time-varying (Ratnaweera, Halgamuge & Watson 2004): c1 falls
//                       linearly from c1 to c1_end and c2 rises from c2 to c2_end over the swarm's
//                       share of the run, so particles first search around their own bests and
//                       only later gather at the social one.
//   population_end      linear population size reduction (as L-SHADE's): the swarm shrinks from
//                       population to population_end particles over its share of the run (the
//                       worst personal best goes; before the merge from the largest sub-swarm),
//                       so the late, refining iterations are more. 0, or a value not below
//                       population, keeps the size.
//   polish              the last fraction of the run's length goes to a (1+1)-CMA-ES (Igel,
//                       Suttorp & Hansen 2006, Cholesky-factor form) started at the global best
//                       with step polish_step x each range of the space it searches
//                       (polish_space); its evaluations count in the budget, one iteration being
//                       a population's worth of them. It does not start while every solution is
//                       infeasible. 0 = off.
//   polish_space        where the polish searches: genotype (the default: in the encoding's
//                       coordinates, each genotype range scaled to 1, a step past the box clamped)
//                       | decision (in the problem's own coordinates, each decision range scaled
//                       to 1: the global best is decoded, each candidate is reflected into the
//                       problem's box, the shape learns from the step so taken, and the candidate
//                       is encoded back (Encoding::encode) and that genotype evaluated through the
//                       run, so the budget, the constraint rule and the best-so-far are the same).
//                       With a spherical encoding the swarm then searches in spherical coordinates
//                       and the polish in cartesian ones: a straight valley of the problem (a
//                       rotated ellipsoid's) is curved in spherical coordinates, where the
//                       CMA-ES's one covariance cannot follow it. Needs an encoding with encode()
//                       (refused otherwise), and one whose decode(encode(x)) is x: so are the
//                       hyperspherical encodings and the free decoupled chain (chain_length 1)
//                       for every x in the box; a chained or anchored spherical chain clamps the
//                       steps and angles it cannot make (spherical_chain.hpp), and the polish
//                       then evaluates a point near its candidate, not the candidate.
//   opposition          opposition-based initialisation (Rahnamayan et al. 2008): the initial
//                       population and its opposite (lower + upper - x) are evaluated and the best
//                       half kept; the extra evaluations count in the budget.
//   restart_after       re-diversification on stagnation: after this many iterations in which the
//                       global best improved by less than restart_tolerance (relative), every
//                       particle but the one holding the global best is drawn afresh from the run's
//                       initial distribution, velocities are zeroed and the inertia and
//                       acceleration schedules start again. The global best is kept: as a particle
//                       of the new swarm (restart_keeps_best, the default), or only in an archive,
//                       so that the fresh swarm is not drawn back into the old basin (the archive's
//                       best is the run's answer if nothing better is found). 0 = off.
//   local_search_every  every this many iterations, a (1+1)-ES with the 1/5th success rule spends
//                       local_search_evaluations evaluations on the global best (step
//                       local_search_step x each genotype range to start with, kept between
//                       calls, reset on restart). Its evaluations count in the budget. 0 = off.
//
// The defaults (5 sub-swarms merged at 80 % of the run, inertia linear from 1.0 to 0.2, c1 from
// 2.5 to 0.5 and c2 from 0.5 to 2.5, 500 particles shrinking to 50, the last 5 % polished; every
// other mechanism off) are what the experiments in docs/algorithms.md ("spso-plus") chose on
// christmas-ref and the rebuilt scenarios: more sub-swarms keep christmas-ref off its eastern
// route but lose on the narrow-pass scenarios; fewer win there but leave some runs east.
//
// Solutions compare by the run's constraint rule (constraints.hpp), like every optimizer.

#include "starling/core/optimizer.hpp"
#include "starling/core/parameters.hpp"

namespace starling::algorithms {

class SpsoPlus {
  public:
    enum class Topology { global, ring, von_neumann };
    enum class Inertia { damped, linear };
    enum class PolishSpace { genotype, decision };
    // The defaults are written once, in parameters(): Settings() is parameters() at their
    // defaults, and Settings(p) reads each field from its parameter by name (spso_plus.cpp).
    struct Settings {
        Settings();
        explicit Settings(const ParameterSet& parameters);
        std::size_t population;
        double inertia;          // w
        double inertia_damping;  // w_damping
        double inertia_end;      // w_end: the linear schedule's final inertia
        double c1;
        double c2;
        bool time_varying_acceleration;  // acceleration: time-varying
        double c1_end;
        double c2_end;
        double velocity_fraction;
        Topology topology;
        std::size_t swarms;        // independent sub-swarms until merge_at
        double merge_at;           // fraction of the run's length
        Inertia inertia_schedule;  // inertia
        bool opposition;
        std::size_t restart_after;  // 0 = no restarts
        double restart_tolerance;
        bool restart_keeps_best;         // false: the fresh swarm does not see the old best
        std::size_t local_search_every;  // 0 = no local search
        std::size_t local_search_evaluations;
        double local_search_step;
        std::size_t population_end;  // 0 = the population stays
        double polish;               // final fraction of the run for the (1+1)-CMA-ES; 0 = none
        double polish_step;
        PolishSpace polish_space;  // the polish's coordinates: the genotype's or the problem's
    };

    explicit SpsoPlus(Settings settings);
    explicit SpsoPlus(const ParameterSet& parameters) : SpsoPlus(Settings(parameters)) {}

    // What one run did, for tests and ablations.
    struct Report {
        std::size_t restarts = 0;
        std::uint64_t swarm_evaluations = 0;  // initial population (and its opposite), moves,
                                              // restarts
        std::uint64_t local_search_evaluations = 0;
        std::uint64_t local_search_successes = 0;
        std::uint64_t removed_particles = 0;
        std::uint64_t polish_evaluations = 0;
        std::uint64_t polish_successes = 0;
        Fitness global_best;  // the swarm's global best at the end
    };

    std::string name() const { return "spso-plus"; }
    const Settings& settings() const { return settings_; }
    void optimize(Run& run) const { (void)optimize_with_report(run); }
    Report optimize_with_report(Run& run) const;

    static std::vector<ParameterSpec> parameters();

  private:
    Settings settings_;
};

}  // namespace starling::algorithms
