// starling: metaheuristic optimisation experiments and UAV path planning.

#include "commands.hpp"

#include "starling/core/error.hpp"
#include "starling/core/plugin_loader.hpp"
#include "starling/core/vector_math.hpp"
#include "starling/core/vector_versions.hpp"
#include "starling/core/version.hpp"
#ifdef STARLING_HAVE_MPI
#include "starling/mpi_session.hpp"
#endif

#include <fmt/format.h>
#include <boost/program_options/errors.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <new>

namespace {

// A plugin that fails to load is reported and skipped: `list` and `--help` keep working, and a
// command that needs one of its components fails with an unknown-name error after this one.
// Plugins from outside the installation (--plugin, STARLING_PLUGIN_PATH, a YAML `plugins:`
// list) run someone's code: each is named on stderr, with its path, as it loads.
bool try_load(const std::filesystem::path& file, starling::Registry& registry,
              bool announce = true) {
    try {
        const auto loaded = starling::load_plugin(file, registry);
        if (loaded && announce)
            std::cerr << "starling: loaded plugin '" << loaded->name << "' (built for starling "
                      << loaded->framework_version << ") from " << loaded->path << "\n";
        return true;
    } catch (const std::exception& e) {
        std::cerr << "starling: " << e.what() << "\n";
        return false;
    }
}

// Plugins come from, in order: the built-in plugin directory next to the executable, the
// directories of STARLING_PLUGIN_PATH, every --plugin PATH given before the command, and the
// `plugins:` list of any YAML file named on the command line (an experiment or a scenario).
// Returns false when an explicitly requested plugin could not be loaded.
bool load_plugins(std::vector<std::string>& args, starling::Registry& registry) {
    bool all_loaded = true;
    for (const auto& file : starling::plugin_files_in(starling::builtin_plugin_directory()))
        all_loaded &= try_load(file, registry, false);
    for (const auto& dir : starling::plugin_path_from_environment())
        for (const auto& file : starling::plugin_files_in(dir))
            all_loaded &= try_load(file, registry);
    while (args.size() >= 2 && (args[0] == "--plugin" || args[0] == "-p")) {
        all_loaded &= try_load(args[1], registry);
        args.erase(args.begin(), args.begin() + 2);
    }
    for (const auto& arg : args) {
        const std::filesystem::path file = arg;
        if ((file.extension() == ".yaml" || file.extension() == ".yml") &&
            std::filesystem::is_regular_file(file)) {
            try {
                for (const auto& plugin : starling::plugins_listed_in(file))
                    all_loaded &= try_load(plugin, registry);
            } catch (const std::exception& e) {
                std::cerr << "starling: " << e.what() << "\n";
                all_loaded = false;
            }
        }
    }
    return all_loaded;
}

void print_usage(const starling::Registry& registry) {
    fmt::print(
        "starling {}: metaheuristic optimisation and UAV path planning\n\n"
        "usage: starling [--plugin LIB.so]... COMMAND [options]   (starling COMMAND --help for "
        "each)\n\n"
        "commands:\n"
        "  list        list algorithms, problems and encodings with their parameters\n"
        "  run         run an experiment (problems x algorithms x runs) from YAML\n"
        "  stats       statistics and tables from a results directory\n"
        "  report      figures and an HTML/Markdown report from a results directory\n"
        "  merge       join the results directories of an experiment's shards (--shard I/N)\n",
        starling::version());
    for (const auto& [name, command] : registry.commands())
        fmt::print("  {:<11} {}\n", name, command.summary);
    fmt::print(
        "\nplugins: --plugin LIB.so (repeatable, before the command), the directories in\n"
        "STARLING_PLUGIN_PATH (colon-separated), or a `plugins:` list in the YAML file given.\n"
        "\nDocumentation: README.md and docs/ in the source tree.\n");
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
    const bool plugins_loaded = load_plugins(args, registry);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        print_usage(registry);
        return args.empty() ? 2 : 0;
    }
    if (args[0] == "--version") {
        fmt::print("starling {} ({})\n", starling::version(), starling::git_commit());
#ifdef STARLING_HAVE_MPI
        fmt::print("MPI: {} (mpirun -n K starling run ...)\n", starling::mpi::library_version());
#else
        fmt::print("MPI: not built in (use --shard I/N and starling merge)\n");
#endif
        // Which vector unit the sines and cosines use; the results are the same on all of them.
        fmt::print("vector sincos: {} (SLEEF, the same bits on every width)\n",
                   starling::vector_math::name(starling::vector_math::selected_width()));
        fmt::print(
            "vector loops: {} (the PSO update, DE's crossover: the same bits on every "
            "version)\n",
            starling::vector_versions::name(starling::vector_versions::selected_version()));
        return 0;
    }
    const std::string command = args[0];
    args.erase(args.begin());
    try {
        if (command == "list") return starling::cli::command_list(args, registry);
        const bool wants_help = std::find(args.begin(), args.end(), "--help") != args.end() ||
                                std::find(args.begin(), args.end(), "-h") != args.end();
        if (!plugins_loaded && !wants_help) {
            std::cerr << "starling " << command << ": a plugin failed to load (see above)\n";
            return 1;
        }
        if (command == "run") return starling::cli::command_run(args, registry);
        if (command == "stats") return starling::cli::command_stats(args, registry);
        if (command == "report") return starling::cli::command_report(args, registry);
        if (command == "merge") return starling::cli::command_merge(args, registry);
        if (const auto* entry = registry.find_command(command)) return entry->run(args, registry);
        std::cerr << "starling: unknown command '" << command << "'\n\n";
        print_usage(registry);
        return 2;
    } catch (const boost::program_options::error& e) {
        std::cerr << "starling " << command << ": " << e.what() << " (see starling " << command
                  << " --help)\n";
        return 2;
    } catch (const std::bad_alloc&) {
        // The last resort: sizes a user writes are checked before memory is taken, so this is
        // a machine short of memory (or a limit set too low by the system).
        std::cerr << "starling " << command
                  << ": out of memory (the system refused an allocation); finished runs are kept "
                     "in the results directory: free memory, use fewer --threads or a smaller "
                     "population, then run again (with --resume for an experiment)\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "starling " << command << ": " << e.what() << "\n";
        return 1;
    }
}
