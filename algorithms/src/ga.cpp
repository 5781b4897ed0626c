#include "starling/algorithms/ga.hpp"
#include "starling/core/vector_math.hpp"

#include "detail/population.hpp"

#include "starling/core/registry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace starling::algorithms {

namespace {

// Bounded simulated binary crossover of two parents (Deb & Agrawal 1995; the bounded spread as
// in Deb's NSGA-II): each coordinate pair is crossed with probability 1/2, the children spread
// around the parents with a polynomial distribution of index eta, narrower near a bound so that
// they stay inside [lo, hi]. The four powers of a crossed coordinate are most of a GA run's time
// taken one at a time, so a pair is crossed in three passes: the random draws, coordinate by
// coordinate in the order of the one-coordinate-at-a-time algorithm; the powers, in two calls on
// the vector units; the children. The same numbers, bit for bit, as one coordinate at a time.
class SimulatedBinaryCrossover {
  public:
    explicit SimulatedBinaryCrossover(std::size_t dimension)
        : coordinate_(dimension),
          sum_(dimension),
          gap_(dimension),
          u_(dimension),
          swap_(dimension),
          base_(2 * dimension),
          exponent_(2 * dimension),
          power_(2 * dimension) {}

    void cross(Vector& y1, Vector& y2, const Bounds& box, double eta, Random& rng) {
        std::size_t crossed = 0;
        for (Eigen::Index d = 0; d < y1.size(); ++d) {
            if (rng.uniform() >= 0.5) continue;
            const double lo = box.lower[d], hi = box.upper[d];
            const double a = std::min(y1[d], y2[d]);
            const double b = std::max(y1[d], y2[d]);
            const double gap = b - a;
            const double u = rng.uniform();
            if (gap <= 1e-14 * std::max(1.0, hi - lo)) continue;
            coordinate_[crossed] = d;
            sum_[crossed] = a + b;
            gap_[crossed] = gap;
            u_[crossed] = u;
            swap_[crossed] = rng.uniform() < 0.5;
            // The spread factors beta of the lower and the upper child.
            base_[2 * crossed] = 1.0 + 2.0 * (a - lo) / gap;
            base_[2 * crossed + 1] = 1.0 + 2.0 * (hi - b) / gap;
            ++crossed;
        }
        if (crossed == 0) return;
        const std::span<double> base(base_.data(), 2 * crossed);
        const std::span<double> exponent(exponent_.data(), 2 * crossed);
        const std::span<double> power(power_.data(), 2 * crossed);
        // alpha = 2 - beta^-(eta + 1), then the spread (u alpha)^(1 / (eta + 1)) or
        // (1 / (2 - u alpha))^(1 / (eta + 1)).
        std::fill(exponent.begin(), exponent.end(), -(eta + 1.0));
        vector_math::pow(base, exponent, power);
        for (std::size_t k = 0; k < 2 * crossed; ++k) {
            const double alpha = 2.0 - power[k];
            const double u = u_[k / 2];
            base[k] = u <= 1.0 / alpha ? u * alpha : 1.0 / (2.0 - u * alpha);
        }
        std::fill(exponent.begin(), exponent.end(), 1.0 / (eta + 1.0));
        vector_math::pow(base, exponent, power);
        for (std::size_t k = 0; k < crossed; ++k) {
            const Eigen::Index d = coordinate_[k];
            const double lo = box.lower[d], hi = box.upper[d];
            double c1 = std::clamp(0.5 * (sum_[k] - power[2 * k] * gap_[k]), lo, hi);
            double c2 = std::clamp(0.5 * (sum_[k] + power[2 * k + 1] * gap_[k]), lo, hi);
            if (swap_[k]) std::swap(c1, c2);
            y1[d] = c1;
            y2[d] = c2;
        }
    }

  private:
    std::vector<Eigen::Index> coordinate_;  // the crossed coordinates, in order
    std::vector<double> sum_, gap_, u_;     // the parents' a + b and b - a, the spread's draw
    std::vector<char> swap_;
    std::vector<double> base_, exponent_, power_;  // two per crossed coordinate
};

// BLX-alpha: both children uniform in the parents' interval widened by alpha on each side.
void blend(double& y1, double& y2, double lo, double hi, double alpha, Random& rng) {
    const double a = std::min(y1, y2);
    const double b = std::max(y1, y2);
    const double reach = alpha * (b - a);
    y1 = std::clamp(rng.uniform(a - reach, b + reach), lo, hi);
    y2 = std::clamp(rng.uniform(a - reach, b + reach), lo, hi);
}

// Deb's bounded polynomial mutation of index eta: small moves likely, none past a bound.
double polynomial_mutation(double y, double lo, double hi, double eta, Random& rng) {
    const double width = hi - lo;
    if (!(width > 0.0)) return y;
    const double u = rng.uniform();
    const double exponent = 1.0 / (eta + 1.0);
    double delta;
    if (u < 0.5) {
        const double room = 1.0 - (y - lo) / width;
        const double value = 2.0 * u + (1.0 - 2.0 * u) * vector_math::pow(room, eta + 1.0);
        delta = vector_math::pow(value, exponent) - 1.0;
    } else {
        const double room = 1.0 - (hi - y) / width;
        const double value = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * vector_math::pow(room, eta + 1.0);
        delta = 1.0 - vector_math::pow(value, exponent);
    }
    return std::clamp(y + delta * width, lo, hi);
}

std::string trim(const std::string& s) {
    const auto first = s.find_first_not_of(" \t");
    if (first == std::string::npos) return "";
    return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

std::vector<std::shared_ptr<const VariationOperator>> resolve_operators(const std::string& list,
                                                                        const Registry& registry) {
    std::vector<std::shared_ptr<const VariationOperator>> operators;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        const std::string name = trim(list.substr(start, comma - start));
        start = comma + 1;
        if (name.empty()) continue;
        const OperatorEntry* entry = nullptr;
        try {
            entry = &registry.variation_operator(name);
        } catch (const Error& e) {
            throw Error(
                fmt::format("ga: parameter 'operators': {} (load the plugin that "
                            "provides it, e.g. the path-planning plugin for path-*)",
                            e.what()));
        }
        operators.push_back(entry->make(default_parameters(entry->info)));
    }
    return operators;
}

}  // namespace

std::vector<ParameterSpec> Ga::parameters() {
    return {
        integer_parameter("population", 500, 2, 1e7,
                          "number of individuals (500, the paper's evaluations per iteration)"),
        integer_parameter("tournament", 2, 1, 1e7, "individuals per selection tournament"),
        integer_parameter("elites", 2, 0, 1e7,
                          "best individuals copied unchanged to the next generation"),
        choice_parameter("crossover", "sbx", {"sbx", "blend"},
                         "simulated binary crossover or blend crossover BLX-alpha"),
        real_parameter("crossover_rate", 0.9, 0.0, 1.0, "probability that a pair is crossed"),
        real_parameter("sbx_eta", 15.0, 0.0, 1000.0,
                       "SBX distribution index (larger: children nearer the parents)"),
        real_parameter("blend_alpha", 0.5, 0.0, 10.0, "BLX-alpha widening of the parents' range"),
        choice_parameter("mutation", "polynomial", {"polynomial", "gaussian"},
                         "polynomial (bounded) or gaussian mutation"),
        real_parameter("mutated_genes", 1.0, 0.0, 1e7,
                       "expected mutated coordinates per child (rate = this / dimension)"),
        real_parameter("polynomial_eta", 20.0, 0.0, 1000.0, "polynomial mutation index"),
        real_parameter("gaussian_sigma", 0.1, 0.0, 10.0,
                       "gaussian mutation step as a fraction of each coordinate's range"),
        text_parameter("operators", std::string(""),
                       "problem-specific operators, comma-separated registered names (e.g. "
                       "path-add-node,path-delete-node,path-merge-nodes); empty: none"),
        real_parameter("operator_rate", 0.2, 0.0, 1.0,
                       "probability that a child is changed by one of the operators"),
    };
}

Ga::Ga(Settings settings) : settings_(std::move(settings)) {
    if (settings_.population < 2) throw Error("ga: population must be at least 2");
    if (settings_.elites >= settings_.population)
        throw Error(fmt::format("ga: elites ({}) must be smaller than population ({})",
                                settings_.elites, settings_.population));
    if (settings_.tournament < 1) throw Error("ga: tournament must be at least 1");
    for (const auto& op : settings_.operators)
        if (!op) throw Error("ga: an operator in settings.operators is null");
}

Ga::Settings::Settings() : Settings(default_parameters({"ga", "", Ga::parameters()})) {}

Ga::Settings::Settings(const ParameterSet& p)
    : population(std::size_t(p.integer("population"))),
      tournament(std::size_t(p.integer("tournament"))),
      elites(std::size_t(p.integer("elites"))),
      crossover(p.text("crossover") == "blend" ? Crossover::blend : Crossover::sbx),
      crossover_rate(p.real("crossover_rate")),
      sbx_eta(p.real("sbx_eta")),
      blend_alpha(p.real("blend_alpha")),
      mutation(p.text("mutation") == "gaussian" ? Mutation::gaussian : Mutation::polynomial),
      mutated_genes(p.real("mutated_genes")),
      polynomial_eta(p.real("polynomial_eta")),
      gaussian_sigma(p.real("gaussian_sigma")),
      operator_rate(p.real("operator_rate")) {}

namespace {

Ga::Settings with_operators(Ga::Settings settings, const ParameterSet& p,
                            const Registry& registry) {
    settings.operators = resolve_operators(p.text("operators"), registry);
    return settings;
}

}  // namespace

Ga::Ga(const ParameterSet& p, const Registry& registry)
    : Ga(with_operators(Settings(p), p, registry)) {}

// One function of about 80 lines, on purpose: a generation (elites, then tournament selection,
// crossover and mutation pair by pair, one batch evaluation) reads in the order the random
// numbers are drawn, and `select` and `mutate` are lambdas over the generation's arrays.
void Ga::optimize(Run& run) const {
    const auto D = Eigen::Index(run.dimension());
    const std::size_t N = settings_.population;
    const std::size_t E = settings_.elites;
    const Bounds& box = run.bounds();
    Random& rng = run.random();
    const double mutation_rate =
        std::min(1.0, settings_.mutated_genes / double(std::max<Eigen::Index>(D, 1)));
    const std::optional<ChainAnchor> anchor = run.problem().anchor();
    const std::string encoding = run.encoding().name();
    const VariationContext context{box, anchor, encoding};

    Matrix X(D, Eigen::Index(N));
    run.initialize(X);
    std::vector<Fitness> f(N, Run::worst());
    run.evaluate(X, f);
    run.end_initialization();

    Matrix next(D, Eigen::Index(N));
    std::vector<Fitness> next_f(N);
    std::vector<std::size_t> order;
    Vector child1(D), child2(D);
    SimulatedBinaryCrossover sbx{std::size_t(D)};

    auto select = [&]() {
        std::size_t winner = std::size_t(rng.below(N));
        for (std::size_t t = 1; t < settings_.tournament; ++t) {
            const std::size_t challenger = std::size_t(rng.below(N));
            if (f[challenger] < f[winner]) winner = challenger;
        }
        return Eigen::Index(winner);
    };
    auto mutate = [&](Vector& child) {
        for (Eigen::Index d = 0; d < D; ++d) {
            if (!(rng.uniform() < mutation_rate)) continue;
            const double lo = box.lower[d], hi = box.upper[d];
            child[d] =
                settings_.mutation == Mutation::polynomial
                    ? polynomial_mutation(child[d], lo, hi, settings_.polynomial_eta, rng)
                    : std::clamp(child[d] + settings_.gaussian_sigma * (hi - lo) * rng.normal(), lo,
                                 hi);
        }
        if (!settings_.operators.empty() && rng.uniform() < settings_.operator_rate) {
            const auto& op =
                settings_.operators[std::size_t(rng.below(settings_.operators.size()))];
            op->apply(as_span(child), context, rng);
        }
        // Operators promise to stay inside the box; clamping makes sure nothing else can leave it.
        box.clamp(as_span(child));
    };

    while (!run.should_stop()) {
        detail::rank_by_fitness(f, order);
        for (std::size_t e = 0; e < E; ++e) {
            next.col(Eigen::Index(e)) = X.col(Eigen::Index(order[e]));
            next_f[e] = f[order[e]];
        }
        for (std::size_t k = E; k < N; k += 2) {
            child1 = X.col(select());
            child2 = X.col(select());
            if (rng.uniform() < settings_.crossover_rate) {
                if (settings_.crossover == Crossover::sbx)
                    sbx.cross(child1, child2, box, settings_.sbx_eta, rng);
                else
                    for (Eigen::Index d = 0; d < D; ++d)
                        blend(child1[d], child2[d], box.lower[d], box.upper[d],
                              settings_.blend_alpha, rng);
            }
            mutate(child1);
            mutate(child2);
            next.col(Eigen::Index(k)) = child1;
            if (k + 1 < N) next.col(Eigen::Index(k + 1)) = child2;
        }
        const auto children = Eigen::Index(N - E);
        run.evaluate(next.rightCols(children), std::span<Fitness>(next_f).subspan(E));
        std::swap(X, next);
        std::swap(f, next_f);
        run.end_iteration();
    }
}

}  // namespace starling::algorithms
