// Reading a results directory for statistics (metrics, zero_below, unfinished experiments) and
// the tables in the paper's layout, on a directory written by hand with known numbers.

#include "experiment_fixtures.hpp"

#include "starling/analysis/analysis.hpp"
#include "starling/analysis/tables.hpp"
#include "starling/experiment/results.hpp"

#include <catch2/catch.hpp>

#include <limits>

using namespace starling;
using nlohmann::json;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// best fitness per problem, algorithm and run:
//   s1: spso 10..14 (mean 12); pso about 10 worse in every run (D+); qpso about the same (N)
//   s2: spso 50..58 (mean 54); pso about 12 better (D-, and the best mean); qpso failed once
const std::vector<std::string> problems{"s1", "s2"};
const std::vector<std::string> algorithms{"spso", "pso", "qpso"};
const std::vector<std::vector<std::vector<double>>> fitness{
    {{10, 11, 12, 13, 14}, {20, 22, 21, 24, 23}, {10.5, 10.5, 12.5, 12.5, 14.5}},
    {{50, 52, 54, 56, 58}, {40, 43, 41, 44, 42}, {inf, 60, 61, 62, 63}}};

// Writes manifest.json, runs.jsonl (leaving out the runs in `skip`) and problems/*.json.
void write_results(const std::filesystem::path& dir, const std::vector<std::size_t>& skip = {}) {
    std::filesystem::create_directories(dir / "problems");
    json experiment{
        {"name", "hand-made"},
        {"runs", 5},
        {"statistics",
         {{"reference", "spso"}, {"alpha", 0.05}, {"metric", "fitness"}, {"zero_below", nullptr}}},
        {"problems", json::array()},
        {"algorithms", json::array()}};
    for (const auto& p : problems) {
        experiment["problems"].push_back({{"label", p}});
        testing::write_text(
            dir / "problems" / (p + ".json"),
            json{{"label", p}, {"known_optimum", {{"value", p == "s1" ? 10.0 : 40.0}}}}.dump());
    }
    for (const auto& a : algorithms)
        experiment["algorithms"].push_back({{"label", a}});
    testing::write_text(dir / "manifest.json",
                        json{{"format", 1}, {"experiment", experiment}}.dump());
    std::string lines;
    std::size_t index = 0;
    for (std::size_t p = 0; p < problems.size(); ++p)
        for (std::size_t a = 0; a < algorithms.size(); ++a)
            for (std::size_t r = 0; r < 5; ++r, ++index) {
                if (std::find(skip.begin(), skip.end(), index) != skip.end()) continue;
                const double f = fitness[p][a][r];
                json record{{"index", index},
                            {"problem", problems[p]},
                            {"algorithm", algorithms[a]},
                            {"run", r},
                            {"best_fitness", std::isfinite(f) ? json(f) : json(nullptr)},
                            {"feasible", std::isfinite(f)},
                            {"violation", std::isfinite(f) ? 0.0 : 7.5},
                            {"terms", {{"F1", std::isfinite(f) ? json(2 * f) : json(nullptr)}}}};
                lines += record.dump() + "\n";
            }
    testing::write_text(dir / "runs.jsonl", lines);
}

}  // namespace

TEST_CASE("the paper's table: Mean | Std | t-test per algorithm, the best mean in bold",
          "[experiments][tables]") {
    testing::TemporaryDirectory tmp;
    write_results(tmp.path());
    const Analysis a = analyze(results::read_results(tmp.path()));
    REQUIRE(a.reference == 0);
    CHECK(a.cells[0][1].t_test.verdict == stats::Significance::reference_better);
    CHECK(a.cells[0][2].t_test.verdict == stats::Significance::no_difference);
    CHECK(a.cells[1][1].t_test.verdict == stats::Significance::reference_worse);
    CHECK(a.cells[1][2].t_test.verdict == stats::Significance::not_applicable);
    CHECK(a.cells[1][2].success_rate == Approx(0.8));
    CHECK(a.cells[0][0].success_rate == 1.0);

    TableOptions markdown;
    markdown.decimals = 1;
    const std::string md = paper_table(a, markdown);
    CHECK_THAT(md, Catch::Contains("| Scenario | spso Mean | spso Std | spso t-test | pso Mean |"));
    CHECK_THAT(
        md, Catch::Contains("| s1 | **12.0** | 1.6 | NA | 22.0 | 1.6 | D+ | 12.1 | 1.7 | N |\n"));
    CHECK_THAT(
        md, Catch::Contains(
                "| s2 | 54.0 | 3.2 | NA | **42.0** | 1.6 | D- | inf (1/5 infeasible) | violation "
                "7.5 | NA |\n"));

    TableOptions latex = markdown;
    latex.format = TableFormat::latex;
    latex.caption = "Fitness, n = 12";
    latex.label = "fitness1";
    const std::string tex = paper_table(a, latex);
    for (const char* part :
         {"\\toprule", "\\midrule", "\\bottomrule", "\\begin{tabular}{lrrcrrcrrc}",
          "\\multicolumn{3}{c}{spso}", "\\cmidrule(lr){2-4}\\cmidrule(lr){5-7}\\cmidrule(lr){8-10}",
          "& Mean & Std & $t$-test", "\\caption{Fitness, n = 12}", "\\label{tab:fitness1}",
          "s1 & \\textbf{12.0} & 1.6 & NA & 22.0 & 1.6 & $D+$ & 12.1 & 1.7 & $N$ \\\\\n",
          "s2 & 54.0 & 3.2 & NA & \\textbf{42.0} & 1.6 & $D-$ & inf (1/5 infeasible) & "
          "violation 7.5 & NA \\\\\n"})
        CHECK_THAT(tex, Catch::Contains(part));

    // The Wilcoxon verdicts instead: five runs can never reach 0.05 (exact p >= 0.0625), and the
    // failed qpso run is a rank, not an NA.
    TableOptions wilcoxon = markdown;
    wilcoxon.wilcoxon_verdicts = true;
    CHECK_THAT(
        paper_table(a, wilcoxon),
        Catch::Contains("spso Wilcoxon |") &&
            Catch::Contains("| s2 | 54.0 | 3.2 | NA | **42.0** | 1.6 | N | inf (1/5 infeasible) | "
                            "violation 7.5 | N |"));

    // Another reference changes every verdict column.
    AnalysisOptions by_pso;
    by_pso.reference = "pso";
    const Analysis b = analyze(results::read_results(tmp.path()), by_pso);
    CHECK_THAT(paper_table(b, markdown),
               Catch::Contains("| s1 | **12.0** | 1.6 | D- | 22.0 | 1.6 | NA |"));
    AnalysisOptions unknown;
    unknown.reference = "ga";
    CHECK_THROWS_WITH(analyze(results::read_results(tmp.path()), unknown),
                      Catch::Contains("'ga'") && Catch::Contains("spso, pso, qpso"));
}

TEST_CASE("the other tables and the tidy CSV", "[experiments][tables]") {
    testing::TemporaryDirectory tmp;
    write_results(tmp.path());
    const Analysis a = analyze(results::read_results(tmp.path()));
    TableOptions options;
    const std::string summary = summary_table(a, options);
    CHECK_THAT(summary,
               Catch::Contains("| s2 | qpso | 5 | inf | n/a | 62.00 | 60.00 | inf | 80% |"));
    const std::string tests = tests_table(a, options);
    CHECK_THAT(tests, Catch::Contains("| s1 | pso |") && Catch::Contains("exact"));
    CHECK_THAT(tests, Catch::Contains("infinite values"));
    const std::string friedman = friedman_table(a, options);
    CHECK_THAT(friedman, Catch::Contains("Friedman test over 2 problems and 3 algorithms"));
    const std::string csv = statistics_csv(a);
    CHECK(std::count(csv.begin(), csv.end(), '\n') == 7);
    CHECK_THAT(csv, Catch::StartsWith("problem,algorithm,metric,runs,mean,std,"));
    CHECK_THAT(csv, Catch::Contains("\ns1,pso,fitness,5,22,"));
    CHECK(parse_table_format("tex") == TableFormat::latex);
    CHECK_THROWS_WITH(parse_table_format("html"), Catch::Contains("markdown, latex or csv"));
}

TEST_CASE("metrics: fitness, error against the known optimum, a cost term, zero_below",
          "[experiments][tables]") {
    testing::TemporaryDirectory tmp;
    write_results(tmp.path());
    const auto fitness_set = results::read_results(tmp.path());
    CHECK(fitness_set.sample(0, 0) == std::vector<double>{10, 11, 12, 13, 14});

    results::ReadOptions error;
    error.metric = "error";
    error.zero_below = 1.5;  // errors below 1.5 in absolute value count as 0
    const auto error_set = results::read_results(tmp.path(), error);
    CHECK(error_set.sample(0, 0) == std::vector<double>{0, 0, 2, 3, 4});
    CHECK(error_set.sample(1, 1) == std::vector<double>{0, 3, 0, 4, 2});

    results::ReadOptions term;
    term.metric = "term:F1";
    CHECK(results::read_results(tmp.path(), term).sample(0, 1) ==
          std::vector<double>{40, 44, 42, 48, 46});
    term.metric = "term:F9";
    CHECK_THROWS_WITH(results::read_results(tmp.path(), term), Catch::Contains("'F9'"));
    term.metric = "speed";
    CHECK_THROWS_WITH(results::read_results(tmp.path(), term), Catch::Contains("unknown metric"));
}

TEST_CASE("an unfinished experiment is read with its runs present", "[experiments][tables]") {
    testing::TemporaryDirectory tmp;
    write_results(tmp.path(), {0, 27});
    // And a torn last line on top.
    {
        std::ofstream out(tmp / "runs.jsonl", std::ios::app);
        out << "{\"index\": 29, \"probl";
    }
    const auto set = results::read_results(tmp.path());
    CHECK(set.torn_tail);
    CHECK(set.records == 28);
    CHECK(set.sample(0, 0).size() == 4);
    const Analysis a = analyze(set);
    CHECK(a.missing_runs == 2);
    // Pairs only where both runs exist: spso's run 0 is missing, so s1 pso pairs 4 runs.
    CHECK(a.cells[0][1].t_test.n == 4);
    CHECK_THROWS_WITH(results::read_results(tmp / "nowhere"), Catch::Contains("no manifest.json"));
}

TEST_CASE("numbers are printed readably", "[experiments][tables]") {
    CHECK(format_number(4683.4) == "4683");
    CHECK(format_number(104.26) == "104.3");
    CHECK(format_number(6.0) == "6.000");
    CHECK(format_number(0.0) == "0");
    CHECK(format_number(1.234e-9) == "1.234e-09");
    CHECK(format_number(2.5e7) == "2.500e+07");
    CHECK(format_number(inf) == "inf");
    CHECK(format_number(std::nan("")) == "n/a");
    CHECK(format_number(4683.4, 0) == "4683");
    CHECK(format_number(0.123456, 2) == "0.12");
}
