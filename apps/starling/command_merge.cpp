#include "commands.hpp"

#include "starling/experiment/merge.hpp"

#include <fmt/format.h>
#include <boost/program_options.hpp>

#include <iostream>

namespace po = boost::program_options;

namespace starling::cli {

int command_merge(const std::vector<std::string>& args, const Registry& registry) {
    (void)registry;  // a merge reads only results directories
    po::options_description options("starling merge DIR-1 ... DIR-N --out DIR");
    options.add_options()("help,h", "show this help")(
        "out,o", po::value<std::string>(), "the merged results directory (new or empty)")(
        "shards", po::value<std::vector<std::string>>(),
        "the shards' results directories (`starling run X.yaml --shard I/N --out DIR-I`)");
    po::positional_options_description positional;
    positional.add("shards", -1);
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    po::notify(vm);
    if (vm.count("help") || !vm.count("shards") || !vm.count("out")) {
        std::cout << "Joins the results directories of the N shards of one experiment (each\n"
                     "written by `starling run X.yaml --shard I/N --out DIR-I`) into the one\n"
                     "directory a single machine would have written: runs.jsonl in index order,\n"
                     "runs.csv, manifest.json, problems/. It refuses shards of different\n"
                     "experiments, overlapping or missing runs and torn files, naming which,\n"
                     "and writes nothing then. See docs/cluster.md.\n\n"
                  << options << "\n";
        return vm.count("help") ? 0 : 2;
    }
    std::vector<std::filesystem::path> shards;
    for (const auto& s : vm["shards"].as<std::vector<std::string>>())
        shards.emplace_back(s);
    const std::filesystem::path out = vm["out"].as<std::string>();
    const MergeOutcome outcome = merge_shards(shards, out);
    for (const auto& w : outcome.warnings)
        std::cerr << "starling merge: warning: " << w << "\n";
    fmt::print("starling merge: {} shards, {} runs, into {}\nstatistics: starling stats {}\n",
               outcome.shards, outcome.runs, out.string(), out.string());
    return 0;
}

}  // namespace starling::cli
