// starling: metaheuristic optimisation experiments and UAV path planning.

#include "commands.hpp"

#include "starling/error.hpp"
#include "starling/version.hpp"

#include <fmt/format.h>
#include <boost/program_options/errors.hpp>

#include <iostream>

namespace {

void print_usage(const starling::Registry& registry) {
    fmt::print(
        "starling {}: metaheuristic optimisation and UAV path planning\n\n"
        "usage: starling COMMAND [options]   (starling COMMAND --help for each)\n\n"
        "commands:\n"
        "  list        list algorithms, problems and encodings with their parameters\n"
        "  run         run an experiment (problems x algorithms x runs) from YAML\n"
        "  stats       statistics and tables from a results directory\n"
        "  report      figures and an HTML/Markdown report from a results directory\n",
        starling::version());
    for (const auto& [name, command] : registry.commands())
        fmt::print("  {:<11} {}\n", name, command.summary);
    fmt::print("\nDocumentation: README.md and docs/ in the source tree.\n");
}

}  // namespace

int main(int argc, char** argv) {
    starling::Registry registry;
    try {
        starling::cli::register_builtin_components(registry);
    } catch (const std::exception& e) {
        std::cerr << "starling: " << e.what() << "\n";
        return 1;
    }
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        print_usage(registry);
        return args.empty() ? 2 : 0;
    }
    if (args[0] == "--version") {
        fmt::print("starling {} ({})\n", starling::version(), starling::git_commit());
        return 0;
    }
    const std::string command = args[0];
    args.erase(args.begin());
    try {
        if (command == "list") return starling::cli::command_list(args, registry);
        if (command == "run") return starling::cli::command_run(args, registry);
        if (command == "stats") return starling::cli::command_stats(args, registry);
        if (command == "report") return starling::cli::command_report(args, registry);
        if (const auto* entry = registry.find_command(command)) return entry->run(args, registry);
        std::cerr << "starling: unknown command '" << command << "'\n\n";
        print_usage(registry);
        return 2;
    } catch (const boost::program_options::error& e) {
        std::cerr << "starling " << command << ": " << e.what() << " (see starling " << command
                  << " --help)\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "starling " << command << ": " << e.what() << "\n";
        return 1;
    }
}
