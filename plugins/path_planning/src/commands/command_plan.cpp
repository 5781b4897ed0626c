// starling plan: one path on one scenario, printed and written as CSV and JSON.

#include "commands.hpp"

#include "starling/core/error.hpp"
#include "starling/core/memory_limits.hpp"
#include "starling/core/solve.hpp"
#include "starling/experiment/experiment.hpp"
#include "starling/experiment/results.hpp"
#include "starling/path_planning/mission/mission.hpp"
#include "starling/path_planning/mission/mission_files.hpp"
#include "starling/path_planning/problem/uav_path_problem.hpp"
#include "starling/path_planning/terrain/geographic_frame.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace po = boost::program_options;

namespace starling::path_planning {

namespace {

using results::number_or_null;
using results::terms_json;
using results::trace_json;

struct Settings {
    std::map<std::string, ParameterValue> algorithm;
    std::map<std::string, ParameterValue> encoding;
    Termination termination;
};

// --set KEY=VALUE: an algorithm parameter, encoding.KEY for the encoding, or a termination
// limit (iterations, evaluations, seconds, target). Values are checked like YAML values.
Settings read_settings(const std::vector<std::string>& sets, const AlgorithmEntry& algorithm,
                       const EncodingEntry& encoding) {
    Settings s;
    for (const std::string& item : sets) {
        const auto equals = item.find('=');
        if (equals == std::string::npos || equals == 0)
            throw Error(fmt::format("--set '{}': expected KEY=VALUE", item));
        const std::string key = item.substr(0, equals);
        const std::string value = item.substr(equals + 1);
        const ConfigLocation where{"--set", key};
        if (key == "iterations" || key == "evaluations") {
            const ParameterSpec spec = integer_parameter(key, 1, 1, 1e15, "");
            const auto n =
                std::uint64_t(std::get<std::int64_t>(parameter_from_text(spec, value, where)));
            (key == "iterations" ? s.termination.iterations : s.termination.evaluations) = n;
        } else if (key == "seconds") {
            const ParameterSpec spec = real_parameter(key, 1, 1e-9, {}, "");
            s.termination.seconds = std::get<double>(parameter_from_text(spec, value, where));
        } else if (key == "target") {
            const ParameterSpec spec = real_parameter(key, 0, {}, {}, "");
            s.termination.target = std::get<double>(parameter_from_text(spec, value, where));
        } else if (key.rfind("encoding.", 0) == 0) {
            const std::string name = key.substr(9);
            const ParameterSpec* spec = encoding.info.find(name);
            if (!spec) {
                std::vector<std::string> names;
                for (const auto& p : encoding.info.parameters)
                    names.push_back("encoding." + p.name);
                throw ConfigError(where, fmt::format("encoding '{}' has no parameter '{}'{}{}",
                                                     encoding.info.name, name,
                                                     names.empty() ? "" : "; expected one of: ",
                                                     fmt::format("{}", fmt::join(names, ", "))));
            }
            s.encoding[name] = parameter_from_text(*spec, value, where);
        } else {
            const ParameterSpec* spec = algorithm.info.find(key);
            if (!spec) {
                std::vector<std::string> names{"iterations", "evaluations", "seconds", "target"};
                for (const auto& p : algorithm.info.parameters)
                    names.push_back(p.name);
                throw ConfigError(where,
                                  fmt::format("'{}' has no parameter '{}'; expected one "
                                              "of: {}, or encoding.KEY",
                                              algorithm.info.name, key, fmt::join(names, ", ")));
            }
            s.algorithm[key] = parameter_from_text(*spec, value, where);
        }
    }
    return s;
}

void write_outputs(const std::filesystem::path& folder, const AnyProblem& problem,
                   const nlohmann::json& plan) {
    std::filesystem::create_directories(folder);
    std::string csv = "index,x,y,agl,amsl\n";
    std::size_t i = 0;
    for (const auto& p : plan["solution"]["path"]) {
        const double amsl = p["amsl"].is_null() ? std::nan("") : p["amsl"].get<double>();
        csv += fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g}\n", i++, p["x"].get<double>(),
                           p["y"].get<double>(), p["agl"].get<double>(), amsl);
    }
    results::write_file_atomically(folder / "path.csv", csv);
    results::write_file_atomically(
        folder / "plan.json",
        plan.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    results::write_file_atomically(
        folder / "problem.json",
        nlohmann::json{{"name", problem.name()}, {"metadata", problem.metadata()}}.dump() + "\n");
}

// The mission options of the command line, checked before any planning is done.
struct ExportRequest {
    std::vector<std::filesystem::path> files;
    MissionOptions options;
};

ExportRequest read_export_request(const po::variables_map& vm) {
    ExportRequest r;
    if (vm.count("export"))
        for (const std::string& f : vm["export"].as<std::vector<std::string>>()) {
            require_mission_format(f);
            r.files.emplace_back(f);
        }
    MissionOptions& o = r.options;
    o.altitude_frame =
        parse_altitude_frame(vm["altitude-frame"].as<std::string>(), "--altitude-frame");
    o.finish = parse_mission_finish(vm["finish"].as<std::string>(), "--finish");
    o.vehicle = parse_vehicle_type(vm["vehicle"].as<std::string>(), "--vehicle");
    o.firmware = parse_firmware(vm["firmware"].as<std::string>(), "--firmware");
    if (vm.count("takeoff")) o.takeoff_altitude = vm["takeoff"].as<double>();
    o.cruise_speed = vm["cruise-speed"].as<double>();
    o.hover_speed = vm["hover-speed"].as<double>();
    check_mission_options(o);
    return r;
}

}  // namespace

AnyProblem make_registered_problem(const Registry& registry, const std::string& scenario,
                                   const std::string& mode, std::size_t nodes) {
    const ProblemEntry& entry = registry.problem("uav-path");
    std::map<std::string, ParameterValue> given{{"scenario", scenario}};
    if (!mode.empty()) given["mode"] = mode;
    if (nodes != 0) given["nodes"] = std::int64_t(nodes);
    const ParameterSet parameters =
        resolve_parameters(entry.info, given, ConfigLocation{"command line", ""});
    return entry.make(parameters, ProblemContext{".", &registry});
}

namespace {

po::options_description plan_options() {
    po::options_description options("starling plan SCENARIO.yaml [options]");
    options.add_options()("help,h", "show this help")(
        "algorithm,a", po::value<std::string>()->default_value("spso"),
        "algorithm (starling list shows them)")(
        "seed,s", po::value<std::uint64_t>()->default_value(1), "random seed")(
        "set", po::value<std::vector<std::string>>()->composing(),
        "KEY=VALUE: an algorithm parameter (e.g. population=500, update=asynchronous), "
        "encoding.KEY=VALUE, or a limit: iterations=200, evaluations=N, seconds=S, target=F")(
        "encoding,e", po::value<std::string>(), "encoding (default: the algorithm's own)")(
        "mode,m", po::value<std::string>(),
        "cost mode: reference or safe (default: the scenario's)")(
        "nodes,n", po::value<std::size_t>(),
        "path points including start and goal (default: the "
        "scenario's)")("out,o", po::value<std::string>(),
                       "write path.csv, plan.json and problem.json here")(
        "quiet,q", "print only the summary line")("scenario", po::value<std::string>(),
                                                  "the scenario file (YAML)");
    po::options_description mission_options("mission export (docs/missions.md)");
    mission_options.add_options()(
        "export,x", po::value<std::vector<std::string>>()->composing(),
        "write the path as a mission file; repeatable. The extension picks "
        "the format: .waypoints (Mission Planner), .plan (QGroundControl), "
        ".kml (Google Earth), .geojson (QGIS), .csv")(
        "altitude-frame", po::value<std::string>()->default_value("relative"),
        "altitudes in the mission items: relative (to home), terrain (above ground) or amsl")(
        "takeoff", po::value<double>(),
        "start with a take-off item climbing to ALT metres above home")(
        "finish", po::value<std::string>()->default_value("none"),
        "end with: land (at the goal), rtl (return to launch) or none")(
        "vehicle", po::value<std::string>()->default_value("copter"), "copter or plane")(
        "firmware", po::value<std::string>()->default_value("ardupilot"), "ardupilot or px4")(
        "cruise-speed", po::value<double>()->default_value(15.0),
        "m/s, QGroundControl's time estimate (planes)")(
        "hover-speed", po::value<double>()->default_value(5.0),
        "m/s, QGroundControl's time estimate (copters)");
    options.add(mission_options);
    return options;
}

void print_plan_help(const po::options_description& options) {
    std::cout << "Plans one UAV path on a scenario and prints its cost terms, feasibility and\n"
                 "waypoints. Default: spso (PSO with the spherical-chain encoding) at the\n"
                 "paper's settings, 500 particles and 200 iterations, as the public code\n"
                 "runs it (death penalty, uniform random paths). Every algorithm takes\n"
                 "--set constraints=deb|death|penalty, penalty_weight=W and\n"
                 "initialization=uniform|problem (docs/algorithms.md).\n"
                 "Exit status: 0 when the path found is feasible, 3 when it is not.\n"
                 "Scenario format: docs/scenarios.md; cost model and cost terms:\n"
                 "docs/cost-model.md.\n\n"
              << options
              << "\nexamples:\n  starling plan configs/scenarios/christmas-ref.yaml "
                 "--set update=synchronous --out plan-out\n"
                 "  starling plan configs/scenarios/christmas-ref.yaml --algorithm pso "
                 "--set constraints=death\n"
                 "  starling plan configs/scenarios/christmas-geo.yaml --takeoff 30 --finish "
                 "land \\\n      --export mission.waypoints --export mission.plan --export "
                 "mission.kml\n";
}

// Before planning: a terrain with no place on Earth cannot give a mission.
void check_exportable(const UavPathProblem* path_problem) {
    if (!path_problem) throw Error("--export needs a uav-path problem");
    const PathModel& m = path_problem->model();
    try {
        GeographicFrame check(*m.terrain, m.mode);
    } catch (const Error& e) {
        throw Error(fmt::format("--export: scenario '{}': {}", m.scenario_file.string(), e.what()));
    }
}

// The optimizer run that `plan` makes, with what it was made from.
struct Planned {
    std::string algorithm_name;
    std::string encoding_name;
    ParameterSet algorithm_parameters;
    ParameterSet encoding_parameters;
    Termination termination;
    std::uint64_t seed = 1;
    RunResult result;
};

Planned plan_path(const po::variables_map& vm, const Registry& registry, const AnyProblem& problem,
                  const std::string& scenario) {
    Planned p;
    p.algorithm_name = vm["algorithm"].as<std::string>();
    const AlgorithmEntry& algorithm = registry.algorithm(p.algorithm_name);
    p.encoding_name =
        vm.count("encoding") ? vm["encoding"].as<std::string>() : algorithm.default_encoding;
    const EncodingEntry& encoding_entry = registry.encoding(p.encoding_name);
    const Settings settings = read_settings(
        vm.count("set") ? vm["set"].as<std::vector<std::string>>() : std::vector<std::string>{},
        algorithm, encoding_entry);
    p.algorithm_parameters =
        resolve_parameters(algorithm.info, settings.algorithm, ConfigLocation{"--set", ""});
    p.encoding_parameters =
        resolve_parameters(encoding_entry.info, settings.encoding, ConfigLocation{"--set", ""});
    p.termination = settings.termination;
    if (!p.termination.any()) p.termination.iterations = 200;
    const AnyOptimizer optimizer = algorithm.make(p.algorithm_parameters, registry);
    const AnyEncoding encoding =
        make_encoding(registry, p.encoding_name, p.encoding_parameters, problem);
    require_population_memory(
        p.algorithm_parameters, encoding.genotype_dimension(), "--set", "",
        fmt::format("scenario {} through encoding '{}'", scenario, p.encoding_name));
    p.seed = vm["seed"].as<std::uint64_t>();
    RunOptions run_options;
    run_options.settings = run_settings(p.algorithm_parameters);
    p.result = solve(problem, encoding, optimizer, p.termination, p.seed, {}, run_options,
                     p.algorithm_name);
    return p;
}

nlohmann::json plan_json(const Planned& p, const PathModel* model, const std::string& scenario,
                         const std::string& mode, std::size_t nodes) {
    const RunResult& result = p.result;
    return {
        {"format", 1},
        {"scenario", model ? model->scenario_file.string() : scenario},
        {"mode", model ? to_string(model->mode) : mode},
        {"nodes", model ? model->nodes : nodes},
        {"units", {{"xy", model ? model->xy_unit() : "?"}, {"z", "m"}}},
        {"algorithm",
         {{"name", p.algorithm_name},
          {"parameters", to_json(p.algorithm_parameters)},
          {"encoding",
           {{"name", p.encoding_name}, {"parameters", to_json(p.encoding_parameters)}}}}},
        {"seed", p.seed},
        {"termination", to_json(p.termination)},
        {"result",
         {{"fitness", number_or_null(result.best_fitness)},
          {"feasible", result.evaluation.feasible},
          {"violation", number_or_null(result.evaluation.violation)},
          {"terms", terms_json(result.evaluation.terms)},
          {"evaluations", result.evaluations},
          {"iterations", result.iterations},
          {"stop_reason", to_string(result.stop_reason)},
          {"wall_seconds", result.wall_seconds}}},
        {"solution", result.solution},
        {"genotype", std::vector<double>(result.best_genotype.begin(), result.best_genotype.end())},
        {"decision", std::vector<double>(result.best_decision.begin(), result.best_decision.end())},
        {"trace", trace_json(result.trace)},
    };
}

// The term table and the waypoints, as the user reads them.
void print_plan_details(const RunResult& result, const UavPathProblem* path_problem) {
    if (path_problem) {
        const PathModel& model = path_problem->model();
        fmt::print("  mode {}, {} nodes, x and y in {}, heights in m\n", to_string(model.mode),
                   model.nodes, model.xy_unit());
        // The names come from the cost model's one list, so a scenario's extra terms show too.
        const std::vector<TermName>& names = path_problem->cost().terms();
        std::size_t key_width = 3;
        for (const TermName& n : names)
            key_width = std::max(key_width, n.key.size());
        for (std::size_t i = 0; i < result.evaluation.terms.size() && i < names.size(); ++i)
            fmt::print("  {:<{}} {:<11} {:.6f}\n", result.evaluation.terms[i].name, key_width,
                       names[i].name == names[i].key ? std::string() : names[i].name,
                       result.evaluation.terms[i].value);
    } else {
        for (const CostTerm& t : result.evaluation.terms)
            fmt::print("  {:<15} {:.6f}\n", t.name, t.value);
    }
    fmt::print("  {:>4} {:>12} {:>12} {:>9} {:>9}\n", "#", "x", "y", "agl", "amsl");
    std::size_t i = 0;
    for (const auto& p : result.solution["path"])
        fmt::print("  {:>4} {:>12.3f} {:>12.3f} {:>9.3f} {:>9.3f}\n", i++, p["x"].get<double>(),
                   p["y"].get<double>(), p["agl"].get<double>(),
                   p["amsl"].is_null() ? std::nan("") : p["amsl"].get<double>());
}

void export_mission(const ExportRequest& request, const UavPathProblem& path_problem,
                    const RunResult& result, bool quiet) {
    const Mission mission =
        build_mission(path_problem.model(),
                      path_problem.path(std::span<const double>(
                          result.best_decision.data(), std::size_t(result.best_decision.size()))),
                      request.options, result.best_fitness, result.evaluation.feasible);
    for (const auto& file : request.files) {
        write_mission(mission, file);
        if (!quiet)
            fmt::print("wrote {} ({} items, altitudes {})\n", file.string(), mission.items.size(),
                       to_string(request.options.altitude_frame));
    }
    const std::size_t low = mission.lowest_leg();
    const MissionWaypoint& from = mission.waypoints[low];
    if (from.leg_clearance) {
        const double c = *from.leg_clearance;
        const PathModel& model = path_problem.model();
        const double required = model.mode == CostMode::safe ? model.ground_clearance : 0.0;
        fmt::print("lowest point over the DEM: {:.1f} m above the ground, on the leg {} -> {}{}\n",
                   c, from.name, mission.waypoints[low + 1].name,
                   c < required ? " (BELOW THE REQUIRED CLEARANCE: do not fly it)" : "");
        if (c < 0.0)
            fmt::print(stderr,
                       "warning: the path passes {:.1f} m under the terrain between waypoints "
                       "(reference mode does not check the ground between waypoints; plan "
                       "in safe mode to fly it)\n",
                       -c);
    }
    if (!result.evaluation.feasible)
        fmt::print(stderr,
                   "warning: the exported path is INFEASIBLE (it breaks a constraint of the "
                   "scenario); do not fly it\n");
}

}  // namespace

int command_plan(const std::vector<std::string>& args, const Registry& registry) {
    const po::options_description options = plan_options();
    po::positional_options_description positional;
    positional.add("scenario", 1);
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    po::notify(vm);
    if (vm.count("help") || !vm.count("scenario")) {
        print_plan_help(options);
        return vm.count("help") ? 0 : 2;
    }
    const std::string scenario = vm["scenario"].as<std::string>();
    const std::string mode = vm.count("mode") ? vm["mode"].as<std::string>() : "";
    const std::size_t nodes = vm.count("nodes") ? vm["nodes"].as<std::size_t>() : 0;
    const bool quiet = vm.count("quiet") != 0;
    const ExportRequest export_request = read_export_request(vm);
    const AnyProblem problem = make_registered_problem(registry, scenario, mode, nodes);
    const auto* path_problem = problem.extract<UavPathProblem>();
    if (!export_request.files.empty()) check_exportable(path_problem);

    const Planned planned = plan_path(vm, registry, problem, scenario);
    const RunResult& result = planned.result;
    const PathModel* model = path_problem ? &path_problem->model() : nullptr;
    const std::string verdict =
        result.evaluation.feasible
            ? std::string("feasible")
            : fmt::format("INFEASIBLE, violation {:.6g}", result.evaluation.violation);
    fmt::print("{}: {} with {}, seed {}: cost {:.6f} ({}) after {} evaluations in {:.3f} s\n",
               model ? model->scenario_name : scenario, planned.algorithm_name,
               planned.encoding_name, planned.seed, result.best_fitness, verdict,
               result.evaluations, result.wall_seconds);
    if (!quiet) print_plan_details(result, path_problem);
    if (vm.count("out")) {
        const std::filesystem::path out = vm["out"].as<std::string>();
        write_outputs(out, problem, plan_json(planned, model, scenario, mode, nodes));
        if (!quiet)
            fmt::print("wrote {}, {}, {}\n", (out / "path.csv").string(),
                       (out / "plan.json").string(), (out / "problem.json").string());
    }
    if (!export_request.files.empty()) export_mission(export_request, *path_problem, result, quiet);
    return result.evaluation.feasible ? 0 : 3;
}

}  // namespace starling::path_planning
