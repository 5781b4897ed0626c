// _starling: the compiled part of the `starling` Python package (python/starling/__init__.py
// is the API users see). Every entry point calls the framework's own functions — the registry,
// solve(), the runner, the results reader — as the `starling` executable does, so the numbers
// are the CLI's bit for bit. The GIL is released while anything runs; a Python problem takes it
// back for each call into Python.

#include "interrupt_observer.hpp"
#include "json_to_python.hpp"
#include "parameters_from_python.hpp"
#include "python_problem.hpp"
#include "result_to_python.hpp"
#include "session.hpp"

#include "starling/core/error.hpp"
#include "starling/core/plugin_loader.hpp"
#include "starling/core/run_settings.hpp"
#include "starling/core/solve.hpp"
#include "starling/core/version.hpp"
#include "starling/experiment/experiment.hpp"
#include "starling/experiment/results.hpp"
#include "starling/experiment/runner.hpp"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <iostream>

namespace py = pybind11;

namespace starling::python {

namespace {

// The optimizer and encoding of one call, resolved and built as `starling plan` builds them.
struct Solver {
    std::string algorithm_name;
    std::string encoding_name;
    ParameterSet algorithm_parameters;
    ParameterSet encoding_parameters;
    AnyOptimizer optimizer;
    AnyEncoding encoding;
};

Solver make_solver(const Registry& registry, const AnyProblem& problem,
                   const std::string& algorithm_name, const std::optional<std::string>& encoding,
                   const py::dict& parameters, const py::dict& encoding_parameters) {
    Solver s;
    s.algorithm_name = algorithm_name;
    const AlgorithmEntry& algorithm = registry.algorithm(algorithm_name);
    s.encoding_name = encoding.value_or(algorithm.default_encoding);
    const EncodingEntry& encoding_entry = registry.encoding(s.encoding_name);
    s.algorithm_parameters =
        parameters_from_python(algorithm.info, parameters, ConfigLocation{"keyword arguments", ""});
    s.encoding_parameters = parameters_from_python(encoding_entry.info, encoding_parameters,
                                                   ConfigLocation{"encoding_params", ""});
    s.optimizer = algorithm.make(s.algorithm_parameters, registry);
    s.encoding = make_encoding(registry, s.encoding_name, s.encoding_parameters, problem);
    return s;
}

py::dict solve_with(const AnyProblem& problem, const Solver& s, Termination termination,
                    std::uint64_t seed) {
    RunResult result;
    InterruptObserver interrupt;
    RunOptions options;  // as `starling plan`: the algorithm's constraint rule and initialization
    options.settings = run_settings(s.algorithm_parameters);
    {
        py::gil_scoped_release release;
        result = solve(problem, s.encoding, s.optimizer, termination, seed, {&interrupt}, options,
                       s.algorithm_name);
    }
    if (interrupt.interrupted()) throw py::error_already_set();  // KeyboardInterrupt
    py::dict d = result_to_python(result);
    d["algorithm"] = s.algorithm_name;
    d["encoding"] = s.encoding_name;
    d["parameters"] = json_to_python(to_json(s.algorithm_parameters));
    d["encoding_parameters"] = json_to_python(to_json(s.encoding_parameters));
    d["seed"] = seed;
    d["termination"] = json_to_python(to_json(termination));
    return d;
}

// The uav-path problem of a scenario, built through the registry exactly as `starling plan`
// and `starling evaluate` build it (make_registered_problem in the path-planning plugin).
AnyProblem scenario_problem(const Registry& registry, const std::string& scenario,
                            const std::string& mode, std::size_t nodes) {
    const ProblemEntry& entry = registry.problem("uav-path");
    std::map<std::string, ParameterValue> given{{"scenario", scenario}};
    if (!mode.empty()) given["mode"] = mode;
    if (nodes != 0) given["nodes"] = std::int64_t(nodes);
    const ParameterSet parameters =
        resolve_parameters(entry.info, given, ConfigLocation{"command line", ""});
    return entry.make(parameters, ProblemContext{".", &registry});
}

py::dict plan(const std::string& scenario, const std::string& algorithm, std::uint64_t seed,
              const std::optional<std::string>& encoding, const std::string& mode,
              std::size_t nodes, const py::dict& parameters, const py::dict& encoding_parameters,
              const py::dict& limits) {
    const auto registry = Session::instance().registry();
    Termination termination = termination_from_python(limits, ConfigLocation{"plan", ""});
    if (!termination.any()) termination.iterations = 200;  // as `starling plan`
    const AnyProblem problem = scenario_problem(*registry, scenario, mode, nodes);
    const Solver s =
        make_solver(*registry, problem, algorithm, encoding, parameters, encoding_parameters);
    py::dict d = solve_with(problem, s, termination, seed);
    d["metadata"] = json_to_python(problem.metadata());
    return d;
}

py::dict optimize(const py::object& user_problem, const std::string& algorithm, std::uint64_t seed,
                  const std::optional<std::string>& encoding, const py::dict& parameters,
                  const py::dict& encoding_parameters, const py::dict& limits) {
    const auto registry = Session::instance().registry();
    const Termination termination = termination_from_python(limits, ConfigLocation{"optimize", ""});
    if (!termination.any())
        throw Error("optimize: give a limit: iterations=, evaluations=, seconds= or target=");
    const bool constrained = py::hasattr(user_problem, "evaluate_constrained") &&
                             !user_problem.attr("evaluate_constrained").is_none();
    const AnyProblem problem = constrained ? AnyProblem(ConstrainedPythonProblem(user_problem))
                                           : AnyProblem(PythonProblem(user_problem));
    const Solver s =
        make_solver(*registry, problem, algorithm, encoding, parameters, encoding_parameters);
    return solve_with(problem, s, termination, seed);
}

py::dict evaluate(const std::string& scenario, const std::string& encoding_name,
                  const py::array_t<double, py::array::c_style | py::array::forcecast>& genotypes,
                  const std::string& mode) {
    const auto registry = Session::instance().registry();
    registry->encoding(encoding_name);  // an unknown name fails here, listing the known ones
    if (genotypes.ndim() != 2)
        throw Error(
            fmt::format("genotypes: expected a 2-D array, one genotype per row; got {} "
                        "dimension(s)",
                        genotypes.ndim()));
    const auto rows = Eigen::Index(genotypes.shape(0));
    const auto dimension = std::size_t(genotypes.shape(1));
    // From here as `starling evaluate` does it
    // (plugins/path_planning/src/commands/command_evaluate.cpp).
    if (dimension % 3 != 0)
        throw Error(fmt::format("genotypes: {} values per row is not 3 per waypoint", dimension));
    const std::size_t waypoints = dimension / 3;
    const AnyProblem problem = scenario_problem(*registry, scenario, mode, waypoints + 2);
    const AnyEncoding encoding = make_encoding(*registry, encoding_name, problem);
    if (encoding.genotype_dimension() != dimension)
        throw Error(
            fmt::format("encoding '{}' has {} genotype values for {} waypoints, the file "
                        "{}",
                        encoding_name, encoding.genotype_dimension(), waypoints, dimension));
    Matrix G(Eigen::Index(dimension), rows);
    for (Eigen::Index j = 0; j < rows; ++j)
        std::copy(genotypes.data(j, 0), genotypes.data(j, 0) + dimension, G.col(j).data());
    Matrix D(Eigen::Index(problem.dimension()), rows);
    std::vector<Evaluation> evaluations(static_cast<std::size_t>(rows));
    {
        py::gil_scoped_release release;
        for (Eigen::Index j = 0; j < rows; ++j) {
            auto decision = std::span<double>(D.col(j).data(), problem.dimension());
            encoding.decode(column(G, j), decision);
            evaluations[std::size_t(j)] = problem.terms(decision);
        }
    }
    py::array_t<double> cost(rows), decision({py::ssize_t(rows), py::ssize_t(D.rows())});
    py::array_t<bool> feasible(rows);
    py::dict terms;
    for (Eigen::Index j = 0; j < rows; ++j) {
        const Evaluation& e = evaluations[std::size_t(j)];
        cost.mutable_at(j) = e.fitness;
        feasible.mutable_at(j) = e.feasible;
        std::copy(D.col(j).data(), D.col(j).data() + D.rows(), decision.mutable_data(j, 0));
        for (const CostTerm& t : e.terms) {
            if (!terms.contains(t.name)) terms[py::str(t.name)] = py::array_t<double>(rows);
            terms[py::str(t.name)].cast<py::array_t<double>>().mutable_at(j) = t.value;
        }
    }
    py::dict d;
    d["cost"] = cost;
    d["feasible"] = feasible;
    d["terms"] = terms;
    d["decision"] = decision;
    return d;
}

py::dict run(const std::filesystem::path& experiment_file,
             const std::optional<std::filesystem::path>& out, std::size_t threads, bool resume,
             bool progress) {
    Session::instance().load_plugins_listed_in(experiment_file);
    const auto registry = Session::instance().registry();
    const Experiment experiment = load_experiment(experiment_file, *registry);
    if (resume && !out) throw Error("--resume needs --out DIR: the results directory to continue");
    RunnerOptions options;
    options.output_directory = out ? *out : default_output_directory(experiment);
    options.threads = threads;
    options.resume = resume;
    options.keep_records = false;  // everything is in runs.jsonl
    options.log = progress ? &std::cerr : nullptr;
    options.progress = progress ? ProgressStyle::lines : ProgressStyle::none;
    RunnerOutcome outcome;
    {
        py::gil_scoped_release release;
        outcome = run_experiment_matrix(experiment, *registry, options);
    }
    py::dict d;
    d["directory"] = options.output_directory->string();
    d["runs_total"] = outcome.runs_total;
    d["runs_done_now"] = outcome.runs_done_now;
    d["runs_done_before"] = outcome.runs_done_before;
    d["threads"] = runner_threads(threads, outcome.runs_done_now);
    d["wall_seconds"] = outcome.wall_seconds;
    return d;
}

// The runs of a results directory, sorted by index. read_results checks the directory first
// (a missing manifest, a damaged line: the errors `starling stats` gives).
py::dict load_results(const std::filesystem::path& directory) {
    const results::ResultSet set = results::read_results(directory);
    results::JsonlContents contents = results::read_jsonl(directory / "runs.jsonl");
    std::stable_sort(contents.records.begin(), contents.records.end(),
                     [](const nlohmann::json& a, const nlohmann::json& b) {
                         return a.value("index", 0) < b.value("index", 0);
                     });
    py::dict d;
    d["manifest"] = json_to_python(set.manifest);
    d["records"] = json_to_python(nlohmann::json(contents.records));
    d["torn_tail"] = contents.torn_tail;
    return d;
}

// `starling list --json` (apps/starling/command_list.cpp) as Python objects.
py::dict list_components() {
    const auto registry = Session::instance().registry();
    const nlohmann::json j = to_json(*registry);
    return json_to_python(j).cast<py::dict>();
}

}  // namespace

}  // namespace starling::python

PYBIND11_MODULE(_starling, m) {
    using namespace starling::python;
    namespace sp = starling::python;
    m.doc() = "starling's compiled core; use the `starling` package (docs/python.md)";
    // starling::Error and its ConfigError (the file and key at fault) keep their messages: the
    // CLI prints the same text after "starling COMMAND: ".
    static py::exception<starling::Error> error(m, "Error", PyExc_RuntimeError);
    static py::exception<starling::ConfigError> config_error(m, "ConfigError", error.ptr());
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const starling::ConfigError& e) {
            config_error(e.what());
        } catch (const starling::Error& e) {
            error(e.what());
        }
    });

    m.def("version", [] { return std::string(starling::version()); });
    m.def("git_commit", [] { return std::string(starling::git_commit()); });
    m.def("load_plugin",
          [](const std::filesystem::path& file) { Session::instance().load_plugin(file); });
    m.def("plugin_files_in", &starling::plugin_files_in);
    m.def("plugins", [] { return Session::instance().registry()->plugins(); });
    m.def("list", &sp::list_components);
    m.def("plan", &sp::plan, py::arg("scenario"), py::arg("algorithm"), py::arg("seed"),
          py::arg("encoding"), py::arg("mode"), py::arg("nodes"), py::arg("parameters"),
          py::arg("encoding_parameters"), py::arg("limits"));
    m.def("optimize", &sp::optimize, py::arg("problem"), py::arg("algorithm"), py::arg("seed"),
          py::arg("encoding"), py::arg("parameters"), py::arg("encoding_parameters"),
          py::arg("limits"));
    m.def("evaluate", &sp::evaluate, py::arg("scenario"), py::arg("encoding"), py::arg("genotypes"),
          py::arg("mode"));
    m.def("run", &sp::run, py::arg("experiment"), py::arg("out"), py::arg("threads"),
          py::arg("resume"), py::arg("progress"));
    m.def("load_results", &sp::load_results, py::arg("directory"));
}
