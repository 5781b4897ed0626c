#include "commands.hpp"

#include "starling/runner.hpp"

#include <boost/program_options.hpp>

#include <iostream>

namespace po = boost::program_options;

namespace starling::cli {

int command_run(const std::vector<std::string>& args, const Registry& registry) {
    po::options_description options("starling run EXPERIMENT.yaml [options]");
    options.add_options()("help,h", "show this help")(
        "out,o", po::value<std::string>(), "write results into this directory")(
        "experiment", po::value<std::string>(), "the experiment file (YAML)");
    po::positional_options_description positional;
    positional.add("experiment", 1);
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    po::notify(vm);
    if (vm.count("help") || !vm.count("experiment")) {
        std::cout << "Runs an experiment: every problem x algorithm x run of the YAML file,\n"
                     "one line per finished run, then a summary table.\n"
                     "The format is described in docs/experiments.md.\n\n"
                  << options << "\n";
        return vm.count("help") ? 0 : 2;
    }
    const Experiment experiment = load_experiment(vm["experiment"].as<std::string>(), registry);
    RunnerOptions runner;
    runner.log = &std::cout;
    if (vm.count("out")) runner.output_directory = vm["out"].as<std::string>();
    const auto records = run_experiment(experiment, registry, runner);
    print_summary(std::cout, experiment, records);
    return 0;
}

}  // namespace starling::cli
