#include "commands.hpp"

#include "starling/core/parameters.hpp"
#include "starling/core/registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>

namespace po = boost::program_options;

namespace starling::cli {

namespace {

void print_parameters(const ComponentInfo& info) {
    for (const auto& p : info.parameters) {
        std::string range;
        if (p.min && p.max)
            range = fmt::format(" [{}, {}]", *p.min, *p.max);
        else if (p.min)
            range = fmt::format(" >= {}", *p.min);
        else if (p.max)
            range = fmt::format(" <= {}", *p.max);
        if (!p.choices.empty()) {
            range = " {";
            for (std::size_t i = 0; i < p.choices.size(); ++i)
                range += (i ? "|" : "") + p.choices[i];
            range += "}";
        }
        const std::string def =
            p.default_value ? format_value(*p.default_value) : std::string("(required)");
        fmt::print("      {:<18} {:<7} = {:<12}{}  {}\n", p.name, to_string(p.type), def, range,
                   p.help);
    }
}

}  // namespace

// Long but flat: the options, then one short loop per kind of component.
int command_list(const std::vector<std::string>& args, const Registry& registry) {
    // Kinds a plugin defines (the path-planning plugin's cost terms) are listed the same way,
    // under their plural: cost-terms.
    const std::vector<std::string> kinds = listed_kinds(registry);
    const std::string kind_names = fmt::format("{}", fmt::join(kinds, ", "));
    po::options_description options("starling list [--json] [KIND]");
    options.add_options()("help,h", "show this help")("json", "print JSON instead of text")(
        "kind", po::value<std::string>(), ("only this kind: " + kind_names).c_str());
    po::positional_options_description positional;
    positional.add("kind", 1);
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    po::notify(vm);
    if (vm.count("help")) {
        std::cout << "Lists every registered algorithm, problem and encoding, and what plugins\n"
                     "add (cost terms), with its parameters (name, type, default, range,\n"
                     "meaning).\n\n"
                  << options << "\n";
        return 0;
    }
    const std::string kind = vm.count("kind") ? vm["kind"].as<std::string>() : "";
    if (!kind.empty() && std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) {
        std::cerr << "starling list: unknown kind '" << kind << "'; expected one of: " << kind_names
                  << "\n";
        return 2;
    }
    auto wanted = [&](const std::string& k) { return kind.empty() || kind == k; };

    if (vm.count("json")) {
        std::cout << to_json(registry, kind.empty() ? std::vector<std::string>{}
                                                    : std::vector<std::string>{kind})
                         .dump(2)
                  << "\n";
        return 0;
    }
    if (wanted("algorithms")) {
        fmt::print("algorithms:\n");
        for (const auto& [name, e] : registry.algorithms()) {
            fmt::print("  {:<14} {} [encoding: {}]\n", name, e.info.summary, e.default_encoding);
            print_parameters(e.info);
        }
    }
    if (wanted("problems")) {
        fmt::print("problems:\n");
        for (const auto& [name, e] : registry.problems()) {
            fmt::print("  {:<14} {}\n", name, e.info.summary);
            print_parameters(e.info);
        }
    }
    if (wanted("encodings")) {
        fmt::print("encodings:\n");
        for (const auto& [name, e] : registry.encodings()) {
            fmt::print("  {:<14} {}\n", name, e.info.summary);
            print_parameters(e.info);
        }
    }
    for (const std::string& k : registry.extension_kinds()) {
        if (!wanted(k + "s")) continue;
        fmt::print("{}s:\n", k);
        for (const ExtensionEntry* e : registry.extensions(k)) {
            fmt::print("  {:<14} {}\n", e->info.name, e->info.summary);
            print_parameters(e->info);
        }
    }
    return 0;
}

}  // namespace starling::cli
