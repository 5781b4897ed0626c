#include "commands.hpp"

#include "starling/analysis/analysis.hpp"
#include "starling/analysis/tables.hpp"
#include "starling/core/error.hpp"

#include <fmt/format.h>
#include <boost/program_options.hpp>

#include <iostream>

namespace po = boost::program_options;

namespace starling::cli {

namespace {

po::options_description stats_options() {
    po::options_description options(
        "starling stats DIR [--reference LABEL] [--format markdown|latex|csv]");
    options.add_options()("help,h", "show this help")(
        "reference,r", po::value<std::string>(),
        "the algorithm every other is tested against (default: the experiment's "
        "statistics.reference, else its first algorithm)")(
        "format,f", po::value<std::string>()->default_value("markdown"),
        "markdown, latex (booktabs) or csv (one tidy table)")(
        "table,t", po::value<std::string>()->default_value("all"),
        "paper (Mean | Std | t-test, the paper's tables 1-3), summary, tests, friedman or all")(
        "metric,m", po::value<std::string>(),
        "fitness, error (fitness - the known optimum) or term:<name> (default: the "
        "experiment's statistics.metric)")(
        "zero-below", po::value<double>(),
        "values below this (in absolute value) count as 0, e.g. 1e-8 for CEC errors")(
        "alpha", po::value<double>(), "significance level (default: the experiment's, 0.05)")(
        "test", po::value<std::string>()->default_value("t-test"),
        "the verdict column of --table paper: t-test (the paper's) or wilcoxon")(
        "decimals", po::value<int>(),
        "digits after the decimal point (default: four significant digits); the paper: 0")(
        "caption", po::value<std::string>(), "LaTeX caption (default: experiment name and metric)")(
        "directory", po::value<std::string>(), "the results directory of `starling run`");
    return options;
}

// The results read and analysed, with a word on stderr for a torn or unfinished directory.
struct Analysed {
    results::ResultSet set;
    Analysis analysis;
};

Analysed read_and_analyse(const po::variables_map& vm, const std::filesystem::path& directory) {
    results::ReadOptions read;
    if (vm.count("metric")) read.metric = vm["metric"].as<std::string>();
    if (vm.count("zero-below")) read.zero_below = vm["zero-below"].as<double>();
    Analysed a{results::read_results(directory, read), {}};
    if (a.set.torn_tail)
        std::cerr << "starling stats: dropped a torn last line of runs.jsonl (an interrupted "
                     "run; `starling run --resume` completes it)\n";
    AnalysisOptions analysis_options;
    if (vm.count("reference")) analysis_options.reference = vm["reference"].as<std::string>();
    if (vm.count("alpha")) analysis_options.alpha = vm["alpha"].as<double>();
    a.analysis = analyze(a.set, analysis_options);
    if (a.analysis.missing_runs)
        std::cerr << fmt::format(
            "starling stats: {} of {} runs are not in {} yet (an unfinished "
            "experiment); the statistics use the runs present\n",
            a.analysis.missing_runs, a.set.runs * a.set.problems.size() * a.set.algorithms.size(),
            directory.string());
    return a;
}

// The tables --table asks for, in the --format asked for.
void print_tables(const po::variables_map& vm, const Analysed& a) {
    const Analysis& analysis = a.analysis;
    TableOptions table;
    table.format = parse_table_format(vm["format"].as<std::string>());
    if (vm.count("decimals")) table.decimals = vm["decimals"].as<int>();
    const std::string test = vm["test"].as<std::string>();
    if (test != "t-test" && test != "wilcoxon")
        throw Error(fmt::format("unknown --test '{}'; expected t-test or wilcoxon", test));
    table.wilcoxon_verdicts = test == "wilcoxon";
    const std::string name = a.set.manifest["experiment"].value("name", std::string("experiment"));
    const std::string caption_base =
        vm.count("caption")
            ? vm["caption"].as<std::string>()
            : fmt::format("{}: {} ({} runs each, reference {})", name, analysis.metric, a.set.runs,
                          analysis.algorithms[analysis.reference]);
    if (table.format == TableFormat::csv) {
        std::cout << statistics_csv(analysis);
        return;
    }
    const std::string which = vm["table"].as<std::string>();
    if (which != "all" && which != "paper" && which != "summary" && which != "tests" &&
        which != "friedman")
        throw Error(
            fmt::format("unknown --table '{}'; expected paper, summary, tests, friedman "
                        "or all",
                        which));
    const bool markdown = table.format == TableFormat::markdown;
    auto section = [&](const std::string& title, const std::string& caption,
                       std::string (*render)(const Analysis&, const TableOptions&)) {
        if (which != "all" && which != title) return;
        table.caption = caption;
        table.label = name + "-" + title;
        if (markdown && which == "all") std::cout << "### " << caption << "\n\n";
        std::cout << render(analysis, table) << "\n";
    };
    section("paper", caption_base, paper_table);
    section("summary", caption_base + " -- summary", summary_table);
    section("tests",
            caption_base + " -- paired tests at alpha " + fmt::format("{}", analysis.alpha),
            tests_table);
    // A Friedman test needs two problems or more: under --table all its empty table is left
    // out for one line saying why (--table friedman still prints it, with the same note).
    if (which == "all" && !analysis.friedman.note.empty())
        std::cout << (markdown ? "" : "% ") << "Friedman ranks: not computed ("
                  << analysis.friedman.note << ").\n";
    else
        section("friedman", caption_base + " -- Friedman ranks and Holm post-hoc", friedman_table);
}

}  // namespace

int command_stats(const std::vector<std::string>& args, const Registry& registry) {
    (void)registry;  // statistics read only the results directory
    const po::options_description options = stats_options();
    po::positional_options_description positional;
    positional.add("directory", 1);
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(options).positional(positional).run(), vm);
    po::notify(vm);
    if (vm.count("help") || !vm.count("directory")) {
        std::cout
            << "Statistics and tables from a results directory: per problem x algorithm\n"
               "mean, std, median, min, max and feasible share; the paired t-test (D+ / D- /\n"
               "N / NA, as in the paper) and the Wilcoxon signed-rank test against a\n"
               "reference; the Friedman test over problems with Holm's post-hoc procedure.\n"
               "See docs/experiments.md.\n\n"
            << options << "\n";
        return vm.count("help") ? 0 : 2;
    }
    print_tables(vm, read_and_analyse(vm, vm["directory"].as<std::string>()));
    return 0;
}

}  // namespace starling::cli
