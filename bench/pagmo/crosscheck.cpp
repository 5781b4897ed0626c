// Cross-check of starling's algorithms against their pagmo2 twins.
//
// For each pair (pso / pagmo-pso, de / pagmo-de, abc / pagmo-bee-colony, ga / pagmo-sga,
// cmaes / pagmo-cmaes), with the same settings where both algorithms have them, the same
// evaluation budget (budget_per_dimension x D) and the same seeds, on the classic functions at
// D = 10 and 30 (shifted, as configs/experiments/benchmark-functions.yaml) and on CEC2014 f1-f10
// at D = 10: the median final error of each, and Wilcoxon's
// signed-rank test (two-sided, paired by seed) of the difference. Prints a Markdown table
// (docs/algorithms.md, "Cross-check with pagmo2", shows it and the command that regenerates it).
//
//   build/release/bench/pagmo_crosscheck [--seeds 15] [--threads 2] [--budget-per-dimension 10000]
//                                        [--suites classic,cec2014] [--pairs pso,de,abc,ga,cmaes]
//                                        [--csv raw.csv] [--output table.md]
//
// Everything is looked up in the registry by name, so the program follows the algorithms and
// problems as they are registered; a pair whose algorithm is missing is reported and skipped.

#include "starling/algorithms/register.hpp"
#include "starling/analysis/statistics.hpp"
#include "starling/core/encodings/register.hpp"
#include "starling/core/random.hpp"
#include "starling/core/solve.hpp"
#include "starling/pagmo/register.hpp"
#include "starling/problems/register.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace starling;
using Values = std::map<std::string, ParameterValue>;

// One algorithm of a pair, with its settings for a genotype dimension D.
struct Side {
    std::string algorithm;
    std::function<Values(std::size_t dimension)> settings;
};

struct Pair {
    std::string key;  // --pairs name
    Side ours;
    Side twin;
    std::string settings;  // what the two share, for the table's caption
};

// PSO's constants are Clerc's (inertia 0.7298, both accelerations 1.49618), the inertia kept
// constant (pagmo has no damping), a global-best topology updated particle by particle (pagmo's
// variant 1 with neighb_type 1; ours with update = asynchronous).
std::vector<Pair> make_pairs() {
    return {
        {"pso",
         {"pso",
          [](std::size_t) {
              return Values{{"population", std::int64_t(50)},
                            {"w", 0.7298},
                            {"w_damping", 1.0},
                            {"c1", 1.49618},
                            {"c2", 1.49618},
                            {"velocity_fraction", 0.5},
                            {"update", std::string("asynchronous")}};
          }},
         {"pagmo-pso",
          [](std::size_t) {
              return Values{{"population", std::int64_t(50)},
                            {"omega", 0.7298},
                            {"eta1", 1.49618},
                            {"eta2", 1.49618},
                            {"max_vel", 0.5},
                            {"variant", std::int64_t(1)},
                            {"neighb_type", std::int64_t(1)}};
          }},
         "50 particles, inertia 0.7298 (constant), c1 = c2 = 1.49618, velocity limit 0.5 of the "
         "range, global best updated particle by particle"},
        {"de",
         {"de",
          [](std::size_t) {
              return Values{{"population", std::int64_t(100)}, {"F", 0.5}, {"CR", 0.9}};
          }},
         {"pagmo-de",
          [](std::size_t) {
              return Values{{"population", std::int64_t(100)},
                            {"F", 0.5},
                            {"CR", 0.9},
                            {"variant", std::int64_t(7)}};
          }},
         "DE/rand/1/bin, 100 individuals, F = 0.5, CR = 0.9"},
        {"abc",
         {"abc",
          [](std::size_t d) {
              return Values{{"population", std::int64_t(50)}, {"limit", std::int64_t(50 * d)}};
          }},
         {"pagmo-bee-colony",
          [](std::size_t d) {
              return Values{{"population", std::int64_t(50)}, {"limit", std::int64_t(50 * d)}};
          }},
         "50 food sources (100 bees), limit = food sources x D (Karaboga's rule)"},
        {"ga",
         {"ga",
          [](std::size_t) {
              return Values{{"population", std::int64_t(100)},
                            {"tournament", std::int64_t(2)},
                            {"crossover", std::string("sbx")},
                            {"crossover_rate", 0.9},
                            {"sbx_eta", 15.0},
                            {"mutation", std::string("polynomial")},
                            {"mutated_genes", 1.0},
                            {"polynomial_eta", 20.0}};
          }},
         {"pagmo-sga",
          [](std::size_t d) {
              return Values{{"population", std::int64_t(100)},
                            {"param_s", std::int64_t(2)},
                            {"selection", std::string("tournament")},
                            {"crossover", std::string("sbx")},
                            {"cr", 0.9},
                            {"eta_c", 15.0},
                            {"mutation", std::string("polynomial")},
                            {"m", 1.0 / double(d)},
                            {"param_m", 20.0}};
          }},
         "100 individuals, binary tournament, SBX (rate 0.9, eta 15), polynomial mutation (eta "
         "20, rate 1/D)"},
        {"cmaes",
         {"cmaes",
          [](std::size_t) {
              return Values{{"population", std::int64_t(0)},
                            {"sigma0", 0.3},
                            {"restarts", std::string("none")}};
          }},
         {"pagmo-cmaes",
          [](std::size_t) {
              return Values{{"population", std::int64_t(0)},
                            {"sigma0", 0.3},
                            {"ftol", 1e-12},
                            {"xtol", 1e-12},
                            {"restart", false}};
          }},
         "lambda = 4 + floor(3 ln D), sigma0 = 0.3 of the range, no restarts, stops on its "
         "tolerances (about 1e-12)"},
    };
}

struct ProblemCase {
    std::string name;
    std::size_t dimension;
    Values parameters;  // besides the dimension
};

std::vector<ProblemCase> make_problems(const std::vector<std::string>& suites) {
    std::vector<ProblemCase> cases;
    auto wanted = [&](const std::string& s) {
        return std::find(suites.begin(), suites.end(), s) != suites.end();
    };
    // The classic functions as configs/experiments/benchmark-functions.yaml runs them: each
    // optimum moved to a seeded random point (so no optimizer profits from an optimum at the
    // centre of the box), the i-th function with shift_seed i.
    const char* classic[] = {"sphere",   "ellipsoid", "rosenbrock", "rastrigin", "ackley",
                             "griewank", "schwefel",  "levy",       "zakharov",  "styblinski-tang"};
    if (wanted("classic"))
        for (std::size_t d : {10, 30})
            for (std::size_t i = 0; i < std::size(classic); ++i)
                cases.push_back({classic[i], d,
                                 Values{{"shift", std::string("random")},
                                        {"shift_seed", std::int64_t(i + 1)}}});
    if (wanted("cec2014"))
        for (int i = 1; i <= 10; ++i)
            cases.push_back({fmt::format("cec2014-f{}", i), 10, {}});
    return cases;
}

std::vector<std::string> split(const std::string& text) {
    std::vector<std::string> parts;
    std::stringstream in(text);
    for (std::string part; std::getline(in, part, ',');)
        if (!part.empty()) parts.push_back(part);
    return parts;
}

struct Options {
    std::size_t seeds = 15;
    std::size_t threads = 2;
    std::uint64_t budget_per_dimension = 10000;
    std::uint64_t base_seed = 2024;
    std::vector<std::string> suites = {"classic", "cec2014"};
    std::vector<std::string> pairs = {"pso", "de", "abc", "ga", "cmaes"};
    std::string csv;
    std::string output;
};

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw Error("option " + arg + " needs a value");
            return argv[++i];
        };
        if (arg == "--seeds")
            o.seeds = std::stoul(value());
        else if (arg == "--threads")
            o.threads = std::max<std::size_t>(1, std::stoul(value()));
        else if (arg == "--budget-per-dimension")
            o.budget_per_dimension = std::stoull(value());
        else if (arg == "--base-seed")
            o.base_seed = std::stoull(value());
        else if (arg == "--suites")
            o.suites = split(value());
        else if (arg == "--pairs")
            o.pairs = split(value());
        else if (arg == "--csv")
            o.csv = value();
        else if (arg == "--output")
            o.output = value();
        else if (arg == "--help" || arg == "-h") {
            std::cout << "pagmo_crosscheck [--seeds N] [--threads N] [--budget-per-dimension N] "
                         "[--base-seed N] [--suites classic,cec2014] [--pairs "
                         "pso,de,abc,ga,cmaes] [--csv FILE] [--output FILE]\n";
            std::exit(0);
        } else {
            throw Error("unknown option " + arg + " (see --help)");
        }
    }
    return o;
}

// Errors below this are 0, as the CEC rules count them.
constexpr double error_floor = 1e-8;

struct Task {
    std::size_t pair;
    bool twin;
    std::size_t problem;
    std::size_t seed;
};

std::string format_error(double e) {
    if (e == 0.0) return "0";
    if (!std::isfinite(e)) return "inf";
    return fmt::format("{:.3g}", e);
}

}  // namespace

int main(int argc, char** argv) try {
    const Options options = parse(argc, argv);
    Registry registry;
    encodings::register_components(registry);
    algorithms::register_components(registry);
    problems::register_components(registry);
    pagmo_bridge::register_components(registry);

    std::vector<Pair> pairs;
    for (const Pair& p : make_pairs()) {
        if (std::find(options.pairs.begin(), options.pairs.end(), p.key) == options.pairs.end())
            continue;
        if (!registry.find_algorithm(p.ours.algorithm) ||
            !registry.find_algorithm(p.twin.algorithm)) {
            std::cerr << "skipping " << p.ours.algorithm << " / " << p.twin.algorithm
                      << ": not registered\n";
            continue;
        }
        pairs.push_back(p);
    }
    std::vector<ProblemCase> cases;
    for (const ProblemCase& c : make_problems(options.suites)) {
        if (registry.find_problem(c.name))
            cases.push_back(c);
        else
            std::cerr << "skipping problem " << c.name << ": not registered\n";
    }

    std::vector<Task> tasks;
    for (std::size_t p = 0; p < pairs.size(); ++p)
        for (std::size_t c = 0; c < cases.size(); ++c)
            for (std::size_t s = 0; s < options.seeds; ++s)
                for (bool twin : {false, true})
                    tasks.push_back({p, twin, c, s});
    // Errors, indexed [pair][problem][side][seed].
    std::vector<double> errors(tasks.size(), 0.0);
    auto slot = [&](const Task& t) {
        return ((t.pair * cases.size() + t.problem) * 2 + (t.twin ? 1 : 0)) * options.seeds +
               t.seed;
    };

    std::atomic<std::size_t> next{0}, done{0};
    std::mutex failure_mutex;
    std::string failure;
    const auto start = std::chrono::steady_clock::now();
    auto worker = [&] {
        for (std::size_t i; (i = next.fetch_add(1)) < tasks.size();) {
            const Task& t = tasks[i];
            try {
                const ProblemCase& c = cases[t.problem];
                const ProblemEntry& pe = registry.problem(c.name);
                Values problem_values = c.parameters;
                problem_values["dimension"] = std::int64_t(c.dimension);
                const AnyProblem problem =
                    pe.make(resolve_parameters(pe.info, problem_values, {"crosscheck", c.name}),
                            ProblemContext{});
                const Side& side = t.twin ? pairs[t.pair].twin : pairs[t.pair].ours;
                const AlgorithmEntry& ae = registry.algorithm(side.algorithm);
                const AnyOptimizer optimizer =
                    ae.make(resolve_parameters(ae.info, side.settings(problem.dimension()),
                                               {"crosscheck", side.algorithm}),
                            registry);
                const AnyEncoding encoding = make_encoding(registry, "cartesian", problem);
                Termination termination;
                termination.evaluations = options.budget_per_dimension * c.dimension;
                // Both sides of a pair get the same seed for the same run index.
                const std::uint64_t seed =
                    derive_seed(options.base_seed, fmt::format("{}-{}", c.name, c.dimension),
                                pairs[t.pair].key, t.seed);
                const RunResult result = solve(problem, encoding, optimizer, termination, seed);
                const double optimum = problem.known_optimum() ? problem.known_optimum()->value : 0;
                double error = std::max(0.0, result.best_fitness - optimum);
                if (error < error_floor) error = 0.0;
                errors[slot(t)] = error;
            } catch (const std::exception& e) {
                std::lock_guard lock(failure_mutex);
                failure = e.what();
                next = tasks.size();
            }
            const std::size_t finished = ++done;
            if (finished % 100 == 0) {
                const double s =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                std::cerr << fmt::format("{}/{} runs, {:.0f} s\n", finished, tasks.size(), s);
            }
        }
    };
    std::vector<std::thread> workers;
    for (std::size_t k = 0; k < options.threads; ++k)
        workers.emplace_back(worker);
    for (auto& w : workers)
        w.join();
    if (!failure.empty()) throw Error("a run failed: " + failure);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    if (!options.csv.empty()) {
        std::ofstream csv(options.csv);
        csv << "pair,algorithm,problem,dimension,seed,error\n";
        for (const Task& t : tasks) {
            const Pair& p = pairs[t.pair];
            csv << fmt::format("{},{},{},{},{},{:.17g}\n", p.key,
                               t.twin ? p.twin.algorithm : p.ours.algorithm, cases[t.problem].name,
                               cases[t.problem].dimension, t.seed, errors[slot(t)]);
        }
    }

    std::ostringstream out;
    out << fmt::format(
        "Budget {} x D evaluations, {} seeds per cell (the same seeds for both sides), errors "
        "f - f* below {:g} counted as 0. p: Wilcoxon signed-rank test, two-sided, paired by "
        "seed; the verdict names the better side when p < 0.05. {} runs in {:.0f} s on {} "
        "threads.\n\n",
        options.budget_per_dimension, options.seeds, error_floor, tasks.size(), seconds,
        options.threads);
    std::vector<std::array<int, 3>> tallies(pairs.size(), {0, 0, 0});
    for (std::size_t p = 0; p < pairs.size(); ++p) {
        const Pair& pair = pairs[p];
        out << fmt::format("**{} vs {}** ({})\n\n", pair.ours.algorithm, pair.twin.algorithm,
                           pair.settings);
        out << fmt::format("| problem | D | {} median | {} median | p | better |\n",
                           pair.ours.algorithm, pair.twin.algorithm);
        out << "|---|---:|---:|---:|---:|---|\n";
        for (std::size_t c = 0; c < cases.size(); ++c) {
            const auto at = [&](bool twin) {
                const std::size_t first = slot({p, twin, c, 0});
                return std::vector<double>(errors.begin() + long(first),
                                           errors.begin() + long(first + options.seeds));
            };
            const std::vector<double> ours = at(false), twin = at(true);
            const auto ours_summary = stats::summarize(ours);
            const auto twin_summary = stats::summarize(twin);
            // Reference = the twin: D+ means the twin is significantly better.
            const stats::TestResult test = stats::wilcoxon_signed_rank(twin, ours);
            std::string better = "-";
            if (test.verdict == stats::Significance::reference_better) {
                better = pair.twin.algorithm;
                ++tallies[p][1];
            } else if (test.verdict == stats::Significance::reference_worse) {
                better = pair.ours.algorithm;
                ++tallies[p][0];
            } else {
                ++tallies[p][2];
            }
            out << fmt::format(
                "| {} | {} | {} | {} | {} | {} |\n", cases[c].name, cases[c].dimension,
                format_error(ours_summary.median), format_error(twin_summary.median),
                std::isnan(test.p_value) ? std::string("n/a") : fmt::format("{:.2g}", test.p_value),
                better);
        }
        out << "\n";
    }
    out << "| pair | ours better | twin better | no significant difference |\n";
    out << "|---|---:|---:|---:|\n";
    for (std::size_t p = 0; p < pairs.size(); ++p)
        out << fmt::format("| {} vs {} | {} | {} | {} |\n", pairs[p].ours.algorithm,
                           pairs[p].twin.algorithm, tallies[p][0], tallies[p][1], tallies[p][2]);

    if (options.output.empty()) {
        std::cout << out.str();
    } else {
        std::ofstream file(options.output);
        file << out.str();
        std::cerr << "wrote " << options.output << "\n";
    }
    return 0;
} catch (const std::exception& e) {
    std::cerr << "pagmo_crosscheck: " << e.what() << "\n";
    return 1;
}
