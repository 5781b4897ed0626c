#pragma once
// Tables from an Analysis, in Markdown, LaTeX (booktabs) or CSV.
//
// paper_table is the layout of the paper's tables 1-3: one row per problem (scenario), and for
// each algorithm the columns Mean | Std | t-test (D+ / D- / N / NA against the reference), the
// best (lowest) mean of each row in bold.

#include "starling/analysis/analysis.hpp"

#include <optional>
#include <string>

namespace starling {

enum class TableFormat { markdown, latex, csv };
// "markdown" | "md", "latex" | "tex", "csv"; throws starling::Error otherwise.
TableFormat parse_table_format(const std::string& text);

struct TableOptions {
    TableFormat format = TableFormat::markdown;
    // Digits after the decimal point for every number; unset: four significant digits in fixed
    // notation between 1e-3 and 1e6, scientific notation outside.
    std::optional<int> decimals;
    std::string caption;  // LaTeX caption
    std::string label;    // LaTeX \label{tab:<label>}; none when empty
    // The verdict column of paper_table: the paired t-test (the paper's) or the Wilcoxon
    // signed-rank test (which still answers when some runs have infinite cost).
    bool wilcoxon_verdicts = false;
};

// A number as tables print it: "inf", "-inf", "n/a" for NaN.
std::string format_number(double value, const std::optional<int>& decimals = std::nullopt);

std::string paper_table(const Analysis& analysis, const TableOptions& options);
// n, mean, std, median, min, max, success rate per problem x algorithm.
std::string summary_table(const Analysis& analysis, const TableOptions& options);
// The t-test and the Wilcoxon test of each algorithm against the reference, with p-values.
std::string tests_table(const Analysis& analysis, const TableOptions& options);
// Average ranks, the Friedman and Iman-Davenport statistics, and Holm's post-hoc comparisons.
std::string friedman_table(const Analysis& analysis, const TableOptions& options);
// Everything above as one tidy CSV table, one row per problem x algorithm.
std::string statistics_csv(const Analysis& analysis);

}  // namespace starling
