// Grey Wolf Optimizer (Mirjalili et al. 2014) as a starling plugin.
//
// The three best wolves (alpha, beta, delta) lead: every wolf moves to the mean of three points,
// one towards each leader, X_k = L_k - A |C L_k - X| with A = 2a r1 - a, C = 2 r2, and a falling
// linearly from 2 to 0 over the run. Positions are clamped to the box.

#include "starling/core/optimizer.hpp"
#include "starling/core/registry.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <vector>

namespace grey_wolf {

class GreyWolf {
  public:
    explicit GreyWolf(std::size_t wolves) : wolves_(wolves) {}
    std::string name() const { return "gwo"; }

    void optimize(starling::Run& run) const {
        const auto D = Eigen::Index(run.dimension());
        const auto M = Eigen::Index(wolves_);
        const auto& box = run.bounds();
        auto& rng = run.random();

        // The run's initial distribution and its constraint rule: Fitness values compare with <
        // under deb, death or penalty alike (docs/algorithms.md).
        starling::Matrix X(D, M);
        run.initialize(X);
        std::vector<starling::Fitness> f(wolves_);
        run.evaluate(X, f);
        run.end_initialization();

        // The schedule of a needs the run's length in iterations.
        const auto& t = run.termination();
        const double length =
            t.iterations ? double(*t.iterations)
                         : (t.evaluations ? double(*t.evaluations) / double(wolves_) : 500.0);

        starling::Matrix leaders(D, 3);
        std::vector<starling::Fitness> leader_f(3, starling::Run::worst());
        std::vector<std::size_t> order(wolves_);
        while (!run.should_stop()) {
            // Update the leaders from the current pack and the previous leaders.
            std::iota(order.begin(), order.end(), 0);
            std::sort(order.begin(), order.end(), [&](auto a, auto b) { return f[a] < f[b]; });
            for (std::size_t k = 0, taken = 0; k < wolves_ && taken < 3; ++k) {
                const auto i = Eigen::Index(order[k]);
                for (std::size_t slot = 0; slot < 3; ++slot) {
                    if (f[order[k]] < leader_f[slot]) {
                        for (std::size_t s = 2; s > slot; --s) {
                            leaders.col(Eigen::Index(s)) = leaders.col(Eigen::Index(s - 1));
                            leader_f[s] = leader_f[s - 1];
                        }
                        leaders.col(Eigen::Index(slot)) = X.col(i);
                        leader_f[slot] = f[order[k]];
                        ++taken;
                        break;
                    }
                }
            }
            const double a = std::max(0.0, 2.0 * (1.0 - double(run.iteration()) / length));
            for (Eigen::Index i = 0; i < M; ++i) {
                for (Eigen::Index d = 0; d < D; ++d) {
                    double sum = 0.0;
                    for (Eigen::Index k = 0; k < 3; ++k) {
                        const double A = 2.0 * a * rng.uniform() - a;
                        const double C = 2.0 * rng.uniform();
                        sum += leaders(d, k) - A * std::abs(C * leaders(d, k) - X(d, i));
                    }
                    X(d, i) = std::clamp(sum / 3.0, box.lower[d], box.upper[d]);
                }
            }
            run.evaluate(X, f);
            run.end_iteration();
        }
    }

  private:
    std::size_t wolves_;
};

void register_components(starling::Registry& registry) {
    registry.add(starling::AlgorithmEntry{
        {"gwo",
         "Grey Wolf Optimizer (Mirjalili et al. 2014), an out-of-tree plugin",
         {starling::integer_parameter("population", 50, 4, 1e6, "number of wolves")}},
        "cartesian",
        "Mirjalili, Mirjalili & Lewis, Advances in Engineering Software 69 (2014) 46-61",
        [](const starling::ParameterSet& p, const starling::Registry&) {
            return starling::AnyOptimizer(GreyWolf(std::size_t(p.integer("population"))));
        }});
}

}  // namespace grey_wolf
