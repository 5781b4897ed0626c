#include "commands.hpp"

#include "starling/parameters.hpp"

#include <fmt/format.h>
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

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

int command_list(const std::vector<std::string>& args, const Registry& registry) {
    po::options_description options("starling list [--json] [algorithms|problems|encodings]");
    options.add_options()("help,h", "show this help")("json", "print JSON instead of text")(
        "kind", po::value<std::string>(), "only this kind: algorithms, problems, encodings");
    po::positional_options_description positional;
    positional.add("kind", 1);
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    po::notify(vm);
    if (vm.count("help")) {
        std::cout << "Lists every registered algorithm, problem and encoding with its "
                     "parameters\n(name, type, default, range, meaning).\n\n"
                  << options << "\n";
        return 0;
    }
    const std::string kind = vm.count("kind") ? vm["kind"].as<std::string>() : "";
    if (!kind.empty() && kind != "algorithms" && kind != "problems" && kind != "encodings") {
        std::cerr << "starling list: unknown kind '" << kind
                  << "'; expected algorithms, problems or encodings\n";
        return 2;
    }
    auto wanted = [&](const char* k) { return kind.empty() || kind == k; };

    if (vm.count("json")) {
        nlohmann::json j;
        if (wanted("algorithms")) {
            j["algorithms"] = nlohmann::json::array();
            for (const auto& [name, e] : registry.algorithms()) {
                auto item = to_json(e.info);
                item["default_encoding"] = e.default_encoding;
                item["reference"] = e.reference;
                item["origin"] = e.origin;
                j["algorithms"].push_back(item);
            }
        }
        if (wanted("problems")) {
            j["problems"] = nlohmann::json::array();
            for (const auto& [name, e] : registry.problems()) {
                auto item = to_json(e.info);
                item["origin"] = e.origin;
                j["problems"].push_back(item);
            }
        }
        if (wanted("encodings")) {
            j["encodings"] = nlohmann::json::array();
            for (const auto& [name, e] : registry.encodings()) {
                auto item = to_json(e.info);
                item["origin"] = e.origin;
                j["encodings"].push_back(item);
            }
        }
        std::cout << j.dump(2) << "\n";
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
    return 0;
}

}  // namespace starling::cli
