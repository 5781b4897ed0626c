#include "starling/experiment/run_matrix.hpp"

#include "starling/core/error.hpp"
#include "starling/core/memory_limits.hpp"
#include "starling/core/observer.hpp"
#include "starling/experiment/results.hpp"

#include <fmt/format.h>

#include <atomic>
#include <exception>
#include <mutex>
#include <new>
#include <thread>

namespace starling {

namespace {

// Thrown out of a run by InterruptWatch when the pool is asked to stop.
struct RunInterrupted {};

class InterruptWatch final : public Observer {
  public:
    explicit InterruptWatch(const std::atomic<int>* flag) : flag_(flag) {}
    Verdict on_iteration(const Progress&) override {
        if (flag_ && flag_->load(std::memory_order_relaxed) != 0) throw RunInterrupted{};
        return Verdict::proceed;
    }

  private:
    const std::atomic<int>* flag_;
};

}  // namespace

RunMatrix::RunMatrix(const Experiment& experiment, const Registry& registry)
    : experiment_(experiment), registry_(registry), specs_(expand_runs(experiment)) {
    // A component's own error (a GA's elites >= population, a shift of the wrong size) is tied to
    // the entry of the experiment file it came from; a ConfigError already names its place (a
    // scenario file, say) and is kept as it is.
    const auto at_entry = [&](const std::string& key, auto&& build) {
        try {
            return build();
        } catch (const ConfigError&) {
            throw;
        } catch (const Error& e) {
            throw ConfigError({experiment.file.string(), key}, e.what());
        }
    };
    const ProblemContext context = problem_context(experiment);
    for (std::size_t p = 0; p < experiment.problems.size(); ++p)
        problems_.push_back(at_entry(fmt::format("problems[{}]", p), [&] {
            return make_problem(registry, experiment.problems[p], context);
        }));
    for (std::size_t a = 0; a < experiment.algorithms.size(); ++a)
        optimizers_.push_back(at_entry(fmt::format("algorithms[{}]", a), [&] {
            return make_optimizer(registry, experiment.algorithms[a]);
        }));
    if (experiment.statistics.metric == "error")
        for (std::size_t p = 0; p < problems_.size(); ++p)
            if (!problems_[p].known_optimum())
                throw ConfigError(
                    {experiment.file.string(), "statistics.metric"},
                    fmt::format("metric 'error' needs a known optimum, and problem "
                                "'{}' ({}) has none; use metric: fitness",
                                experiment.problems[p].label, experiment.problems[p].name));
    for (std::size_t p = 0; p < problems_.size(); ++p)
        for (std::size_t a = 0; a < experiment.algorithms.size(); ++a) {
            const AlgorithmSetup& setup = experiment.algorithms[a];
            const AnyEncoding encoding = at_entry(fmt::format("algorithms[{}].encoding", a), [&] {
                return make_encoding(registry, setup.encoding, setup.encoding_parameters,
                                     problems_[p]);
            });
            require_population_memory(setup.parameters, encoding.genotype_dimension(),
                                      experiment.file.string(), fmt::format("algorithms[{}].", a),
                                      fmt::format("problem '{}' through encoding '{}'",
                                                  experiment.problems[p].label, setup.encoding));
        }
}

RunResult RunMatrix::run(const RunSpec& spec, ProblemCopies& copies, Observer* observer) const {
    if (copies.size() != problems_.size()) copies.resize(problems_.size());
    auto& problem = copies[spec.problem];
    if (!problem) problem = problems_[spec.problem];  // a deep copy; the prototype is only read
    const AlgorithmSetup& algorithm = experiment_.algorithms[spec.algorithm];
    const AnyEncoding encoding =
        make_encoding(registry_, algorithm.encoding, algorithm.encoding_parameters, *problem);
    RunOptions run_options;
    run_options.settings = run_settings(algorithm.parameters);
    std::vector<Observer*> observers;
    if (observer) observers.push_back(observer);
    return solve(*problem, encoding, optimizers_[spec.algorithm],
                 run_termination(experiment_, spec), spec.seed, std::move(observers), run_options,
                 algorithm.label, experiment_.trace_every);
}

std::string RunMatrix::record_line(const RunSpec& spec, const RunResult& result) const {
    return results::run_record(experiment_, spec, result, experiment_.trace_every)
               .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) +
           "\n";
}

std::string RunMatrix::describe(const RunSpec& spec) const {
    return fmt::format("run {} ({} x {}, run {}, seed {})", spec.index,
                       experiment_.problems[spec.problem].label,
                       experiment_.algorithms[spec.algorithm].label, spec.run, spec.seed);
}

bool run_pool(const RunMatrix& matrix, std::size_t threads, const RunPool& pool) {
    std::atomic<bool> failed{false};
    std::mutex mutex;  // serialises next (for safety), finished and failed
    const auto interrupted = [&] {
        return pool.interrupt && pool.interrupt->load(std::memory_order_relaxed) != 0;
    };
    auto worker = [&]() {
        RunMatrix::ProblemCopies copies;
        InterruptWatch watch(pool.interrupt);
        while (!failed && !interrupted()) {
            std::optional<RunSpec> spec = pool.next();
            if (!spec) return;
            try {
                RunResult result = matrix.run(*spec, copies, pool.interrupt ? &watch : nullptr);
                std::string line = pool.with_lines ? matrix.record_line(*spec, result) : "";
                std::lock_guard lock(mutex);
                pool.finished(*spec, std::move(result), std::move(line));
            } catch (const RunInterrupted&) {
                return;  // abandoned, not written: --resume does it again
            } catch (const std::bad_alloc&) {
                std::lock_guard lock(mutex);
                if (!failed.exchange(true))
                    pool.failed(*spec,
                                "it ran out of memory (the system refused an allocation); the "
                                "runs finished before it are kept: free memory or use fewer "
                                "threads, then --resume");
            } catch (const std::exception& e) {
                std::lock_guard lock(mutex);
                if (!failed.exchange(true)) pool.failed(*spec, e.what());
            } catch (...) {
                std::lock_guard lock(mutex);
                if (!failed.exchange(true)) pool.failed(*spec, "an unknown exception");
            }
        }
    };
    if (threads <= 1) {
        worker();
    } else {
        std::vector<std::thread> workers;
        for (std::size_t t = 0; t < threads; ++t)
            workers.emplace_back(worker);
        for (auto& t : workers)
            t.join();
    }
    return failed;
}

}  // namespace starling
