#include "contract_checks.hpp"

#include "starling/core/run_settings.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>

namespace starling::testing {

namespace {

template <class... T>
std::string text(const T&... parts) {
    std::ostringstream out;
    out.precision(17);
    (out << ... << parts);
    return out.str();
}

// Runs a check; an exception (a genotype outside the box, a refused setting) is a fault too.
template <class Check>
Faults guarded(Check&& check) {
    try {
        return check();
    } catch (const std::exception& e) {
        return {text("threw: ", e.what())};
    }
}

bool names_a_population(const std::string& name) {
    const std::string suffix = "_population";
    return name == "population" || name == "size" ||
           (name.size() > suffix.size() &&
            name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0);
}

bool is_run_parameter(const std::string& name) {
    const std::vector<std::string>& run = run_parameter_names();
    return std::find(run.begin(), run.end(), name) != run.end();
}

// The other values of a choice or boolean parameter.
std::vector<ParameterValue> other_values(const ParameterSpec& spec) {
    std::vector<ParameterValue> values;
    if (!spec.default_value) return values;
    if (spec.type == ParameterType::boolean) {
        values.emplace_back(!std::get<bool>(*spec.default_value));
    } else if (spec.type == ParameterType::choice) {
        for (const std::string& choice : spec.choices)
            if (choice != std::get<std::string>(*spec.default_value)) values.emplace_back(choice);
    }
    return values;
}

bool builds(const ContractCase& c, const Registry& registry) {
    try {
        (void)make_case(c, registry);
        return true;
    } catch (const Error&) {
        return false;
    }
}

}  // namespace

std::string ContractCase::label() const {
    std::string out = algorithm;
    std::string sep = " (";
    for (const auto& [name, value] : parameters) {
        out += sep + name + ": " + format_value(value);
        sep = ", ";
    }
    return parameters.empty() ? out : out + ")";
}

Overrides small_settings(const ComponentInfo& info, std::int64_t size) {
    Overrides small;
    for (const ParameterSpec& spec : info.parameters) {
        if (spec.type != ParameterType::integer || !names_a_population(spec.name)) continue;
        if (!spec.default_value) continue;
        const std::int64_t value = std::get<std::int64_t>(*spec.default_value);
        if (value == 0 || value <= size) continue;
        small[spec.name] = std::max(size, std::int64_t(spec.min.value_or(0.0)));
    }
    return small;
}

std::vector<ContractCase> contract_cases(const Registry& registry, std::int64_t size) {
    std::vector<ContractCase> cases;
    for (const auto& [name, entry] : registry.algorithms())
        cases.push_back({name, small_settings(entry.info, size)});
    for (const auto& [name, entry] : registry.algorithms()) {
        for (const ParameterSpec& spec : entry.info.parameters) {
            if (is_run_parameter(spec.name)) continue;
            for (const ParameterValue& value : other_values(spec)) {
                ContractCase variant{name, small_settings(entry.info, size)};
                variant.parameters[spec.name] = value;
                if (builds(variant, registry)) cases.push_back(std::move(variant));
            }
        }
    }
    return cases;
}

AnyOptimizer make_case(const ContractCase& c, const Registry& registry) {
    return make_algorithm(c.algorithm, c.parameters, registry);
}

Faults check_stays_in_box(const AnyOptimizer& optimizer) {
    return guarded([&] {
        Faults faults;
        // The sphere's centre is outside [-5, 5]^6: the best points lie on the box's faces.
        const AnyProblem problem = ShiftedSphere(6, Vector::Constant(6, 9.0));
        const RunResult r = run_checked(problem, optimizer, evaluations(6000), 3);
        if (r.best_genotype.maxCoeff() > 5.0 || r.best_genotype.minCoeff() < -5.0)
            faults.push_back("the best genotype is outside the box");
        // Near the corner (5, ..., 5): 6 x 16 there.
        if (!(r.best_fitness < 6 * 4.0 * 4.0 + 1.0))
            faults.push_back(text("best ", r.best_fitness, " is far from the corner's 96"));
        return faults;
    });
}

Faults check_budget_exact(const AnyOptimizer& optimizer) {
    return guarded([&] {
        Faults faults;
        // 1234 is no multiple of any population used here.
        const RunResult r = run_checked(ShiftedSphere(10), optimizer, evaluations(1234), 11);
        if (r.stop_reason == StopReason::optimizer) {
            // A converged CMA-ES without restarts may end early, never late.
            if (r.evaluations > 1234) faults.push_back(text(r.evaluations, " evaluations > 1234"));
        } else {
            if (r.stop_reason != StopReason::evaluations)
                faults.push_back(
                    text("stop reason ", to_string(r.stop_reason), ", not evaluations"));
            if (r.evaluations != 1234)
                faults.push_back(text(r.evaluations, " evaluations of a budget of 1234"));
        }
        if (r.trace.empty()) return Faults{"no trace"};
        if (r.trace.back().evaluations != r.evaluations)
            faults.push_back(text("the trace ends at ", r.trace.back().evaluations,
                                  " evaluations, the run at ", r.evaluations));
        if (r.trace.front().iteration != 0) faults.push_back("the trace does not start at 0");
        return faults;
    });
}

Faults check_iterations_traced(const AnyOptimizer& optimizer) {
    return guarded([&] {
        Faults faults;
        const RunResult r = run_checked(ShiftedSphere(10), optimizer, iterations(25), 5);
        if (r.stop_reason != StopReason::optimizer &&
            (r.stop_reason != StopReason::iterations || r.iterations != 25))
            faults.push_back(text(r.iterations, " iterations (stop reason ",
                                  to_string(r.stop_reason), ") of a limit of 25"));
        // Iteration 0 is the initial population.
        if (r.trace.size() != r.iterations + 1)
            return Faults{text(r.trace.size(), " trace points for ", r.iterations, " iterations")};
        for (std::size_t k = 0; k < r.trace.size(); ++k) {
            if (r.trace[k].iteration != k)
                faults.push_back(text("trace point ", k, " is iteration ", r.trace[k].iteration));
            if (k > 0 && !(r.trace[k].evaluations > r.trace[k - 1].evaluations))
                faults.push_back(text("iteration ", k, " evaluated nothing"));
            if (k > 0 && r.trace[k].best_fitness > r.trace[k - 1].best_fitness)
                faults.push_back(text("the best got worse at iteration ", k));
        }
        return faults;
    });
}

Faults check_stops_at_target(const AnyOptimizer& optimizer) {
    return guarded([&] {
        Faults faults;
        const RunResult r =
            run_checked(ShiftedSphere(4), optimizer, Termination{20000, {}, 1.0, {}}, 2);
        if (r.stop_reason != StopReason::target)
            faults.push_back(text("stop reason ", to_string(r.stop_reason), ", not target"));
        if (!(r.best_fitness <= 1.0)) faults.push_back(text("best ", r.best_fitness, " > 1"));
        if (r.evaluations >= 20000) faults.push_back("the whole budget was spent");
        return faults;
    });
}

Faults check_deterministic(const AnyOptimizer& optimizer) {
    return guarded([&] {
        Faults faults;
        const AnyProblem problem = ShiftedSphere(10);
        const RunResult first = run_checked(problem, optimizer, evaluations(2000), 42);
        const RunResult again = run_checked(problem, optimizer, evaluations(2000), 42);
        const RunResult other = run_checked(problem, optimizer, evaluations(2000), 43);
        // Bit-identical, not approximately.
        if (first.best_fitness != again.best_fitness || first.best_genotype != again.best_genotype)
            faults.push_back(
                text("seed 42 twice: best ", first.best_fitness, ", then ", again.best_fitness));
        if (first.trace.size() != again.trace.size()) {
            faults.push_back("seed 42 twice: traces of different lengths");
        } else {
            for (std::size_t k = 0; k < first.trace.size(); ++k)
                if (first.trace[k].evaluations != again.trace[k].evaluations ||
                    first.trace[k].best_fitness != again.trace[k].best_fitness) {
                    faults.push_back(text("seed 42 twice: traces differ at point ", k));
                    break;
                }
        }
        if (first.best_genotype == other.best_genotype)
            faults.push_back("seeds 42 and 43 give the same best genotype");
        return faults;
    });
}

Faults check_through_encoding(const AnyOptimizer& optimizer, const std::string& encoding) {
    return guarded([&] {
        Faults faults;
        const ToyPath path;
        const RunResult r = run_checked(path, optimizer, evaluations(3000), 8, encoding);
        if (!std::isfinite(r.best_fitness))
            return Faults{text("best ", r.best_fitness, " is not finite")};
        if (r.best_fitness < path.straight_length() - 1e-9)
            faults.push_back(text("best ", r.best_fitness, " is below the straight length"));
        // A random path through four random waypoints is about twice as long as the straight
        // one; every optimizer does much better than that in 3000 evaluations.
        if (!(r.best_fitness < 1.5 * path.straight_length()))
            faults.push_back(text("best ", r.best_fitness, " is not below 1.5 x the straight ",
                                  path.straight_length()));
        if (r.stop_reason != StopReason::optimizer && r.evaluations != 3000)
            faults.push_back(text(r.evaluations, " evaluations of a budget of 3000"));
        return faults;
    });
}

Faults check_infinite_everywhere(const AnyOptimizer& optimizer) {
    return guarded([&] {
        Faults faults;
        const AnyProblem problem = InfiniteEverywhere(5);
        const RunResult budget = run_checked(problem, optimizer, evaluations(2345), 1);
        // An optimizer that cannot go on may say so and end early (stop reason "optimizer").
        const bool ended =
            budget.stop_reason == StopReason::optimizer
                ? budget.evaluations <= 2345
                : budget.evaluations == 2345 && budget.stop_reason == StopReason::evaluations;
        if (!ended)
            faults.push_back(text("budget 2345: ", budget.evaluations, " evaluations, stop reason ",
                                  to_string(budget.stop_reason)));
        if (!std::isinf(budget.best_fitness))
            faults.push_back(text("budget 2345: best ", budget.best_fitness, " is not +inf"));
        if (!budget.best_genotype.allFinite())
            faults.push_back("budget 2345: the best genotype is not finite");
        const RunResult limit = run_checked(problem, optimizer, iterations(60), 1);
        if (limit.iterations != 60 && limit.stop_reason != StopReason::optimizer)
            faults.push_back(text("limit 60: ", limit.iterations, " iterations"));
        if (!limit.best_genotype.allFinite())
            faults.push_back("limit 60: the best genotype is not finite");
        return faults;
    });
}

Faults check_no_variables(const AnyOptimizer& optimizer) {
    struct Empty {
        Bounds box = Bounds::uniform(0, 0.0, 1.0);
        std::string name() const { return "empty"; }
        std::size_t dimension() const { return 0; }
        const Bounds& bounds() const { return box; }
        double evaluate(std::span<const double>) const { return 1.0; }
    };
    try {
        const RunResult r = run_checked(Empty{}, optimizer, evaluations(50), 1);
        if (r.evaluations > 50) return {text(r.evaluations, " evaluations of a budget of 50")};
        return {};
    } catch (const Error& e) {
        if (std::string(e.what()).find("no coordinates") == std::string::npos)
            return {text("refused without saying 'no coordinates': ", e.what())};
        return {};
    } catch (const std::exception& e) {
        return {text("threw: ", e.what())};
    }
}

std::string describe(const Faults& faults) {
    std::string out;
    for (const std::string& fault : faults)
        out += (out.empty() ? "" : "; ") + fault;
    return out.empty() ? "no faults" : out;
}

}  // namespace starling::testing
