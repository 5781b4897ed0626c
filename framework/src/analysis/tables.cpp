#include "starling/analysis/tables.hpp"

#include "starling/core/error.hpp"
#include "starling/experiment/results.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <limits>

namespace starling {

namespace {

std::string escape_latex(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '\\':
                out += "\\textbackslash{}";
                break;
            case '&':
            case '%':
            case '$':
            case '#':
            case '_':
            case '{':
            case '}':
                out += '\\';
                out += c;
                break;
            case '~':
                out += "\\textasciitilde{}";
                break;
            case '^':
                out += "\\textasciicircum{}";
                break;
            default:
                out += c;
        }
    }
    return out;
}

std::string escape_markdown(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '|') out += '\\';
        out += c;
    }
    return out;
}

std::string escape(const std::string& text, TableFormat format) {
    return format == TableFormat::latex ? escape_latex(text) : escape_markdown(text);
}

std::string bold(const std::string& text, TableFormat format) {
    return format == TableFormat::latex ? "\\textbf{" + text + "}" : "**" + text + "**";
}

std::string verdict(const stats::TestResult& test, TableFormat format) {
    const std::string v = stats::to_string(test.verdict);
    if (format != TableFormat::latex || v == "NA") return v;
    return "$" + v + "$";  // the paper typesets D+, D-, N in math mode
}

std::string p_value(double p) {
    if (std::isnan(p)) return "n/a";
    if (p == 0.0) return "0";
    if (p < 1e-4) return fmt::format("{:.2e}", p);
    return fmt::format("{:.4f}", p);
}

// A row of cells joined for the format; LaTeX rows end with \\.
std::string row(const std::vector<std::string>& cells, TableFormat format) {
    std::string out;
    if (format == TableFormat::latex) {
        for (std::size_t i = 0; i < cells.size(); ++i) {
            if (i) out += " & ";
            out += cells[i];
        }
        out += " \\\\\n";
        return out;
    }
    if (format == TableFormat::csv) {
        for (std::size_t i = 0; i < cells.size(); ++i) {
            if (i) out += ',';
            out += results::csv_field(cells[i]);
        }
        out += '\n';
        return out;
    }
    out = "|";
    for (const auto& c : cells)
        out += " " + c + " |";
    return out + "\n";
}

std::string markdown_rule(const std::vector<char>& alignments) {
    std::string out = "|";
    for (char a : alignments)
        out += a == 'l' ? ":---|" : a == 'c' ? ":---:|" : "---:|";
    return out + "\n";
}

std::string latex_begin(const TableOptions& options, const std::string& columns) {
    std::string out = "% needs \\usepackage{booktabs}\n\\begin{table}[htbp]\n\\centering\n";
    if (!options.caption.empty()) out += "\\caption{" + escape_latex(options.caption) + "}\n";
    if (!options.label.empty()) {
        std::string label;
        for (char c : options.label)
            label += std::isalnum(static_cast<unsigned char>(c)) ? char(std::tolower(c)) : '-';
        out += "\\label{tab:" + label + "}\n";
    }
    return out + "\\begin{tabular}{" + columns + "}\n\\toprule\n";
}

std::string latex_end() {
    return "\\bottomrule\n\\end{tabular}\n\\end{table}\n";
}

double nan_value() {
    return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

TableFormat parse_table_format(const std::string& text) {
    if (text == "markdown" || text == "md") return TableFormat::markdown;
    if (text == "latex" || text == "tex") return TableFormat::latex;
    if (text == "csv") return TableFormat::csv;
    throw Error(fmt::format("unknown table format '{}'; expected markdown, latex or csv", text));
}

std::string format_number(double value, const std::optional<int>& decimals) {
    if (std::isnan(value)) return "n/a";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    if (decimals) return fmt::format("{:.{}f}", value, std::max(0, *decimals));
    const double magnitude = std::abs(value);
    if (magnitude == 0.0) return "0";
    if (magnitude >= 1e6 || magnitude < 1e-3) return fmt::format("{:.3e}", value);
    const int digits = std::max(0, 3 - int(std::floor(std::log10(magnitude))));
    return fmt::format("{:.{}f}", value, digits);
}

namespace {

// The paper table's header: a Mean, Std and test column for each algorithm.
std::string paper_table_head(const Analysis& a, const TableOptions& options) {
    const TableFormat f = options.format;
    std::string out;
    const std::size_t k = a.algorithms.size();
    if (f == TableFormat::latex) {
        std::string columns = "l";
        for (std::size_t j = 0; j < k; ++j)
            columns += "rrc";
        out += latex_begin(options, columns);
        std::vector<std::string> head{"Scenario"}, sub{""};
        std::string rules;
        for (std::size_t j = 0; j < k; ++j) {
            head.push_back("\\multicolumn{3}{c}{" + escape_latex(a.algorithms[j]) + "}");
            sub.insert(sub.end(),
                       {"Mean", "Std", options.wilcoxon_verdicts ? "Wilcoxon" : "$t$-test"});
            rules += fmt::format("\\cmidrule(lr){{{}-{}}}", 2 + 3 * j, 4 + 3 * j);
        }
        out += row(head, f) + rules + "\n" + row(sub, f) + "\\midrule\n";
    } else {
        std::vector<std::string> head{f == TableFormat::csv ? "problem" : "Scenario"};
        std::vector<char> align{'l'};
        for (std::size_t j = 0; j < k; ++j) {
            const std::string name = escape(a.algorithms[j], f);
            head.insert(head.end(), {name + " Mean", name + " Std",
                                     name + (options.wilcoxon_verdicts ? " Wilcoxon" : " t-test")});
            align.insert(align.end(), {'r', 'r', 'c'});
        }
        out += row(head, f);
        if (f == TableFormat::markdown) out += markdown_rule(align);
    }
    return out;
}

}  // namespace

std::string paper_table(const Analysis& a, const TableOptions& options) {
    const TableFormat f = options.format;
    const std::size_t k = a.algorithms.size();
    std::string out = paper_table_head(a, options);
    for (std::size_t p = 0; p < a.problems.size(); ++p) {
        double best = std::numeric_limits<double>::infinity();
        bool any = false;
        for (const auto& cell : a.cells[p])
            if (!std::isnan(cell.summary.mean) && (!any || cell.summary.mean < best)) {
                best = cell.summary.mean;
                any = true;
            }
        std::vector<std::string> cells{escape(a.problems[p], f)};
        for (std::size_t j = 0; j < k; ++j) {
            const CellAnalysis& cell = a.cells[p][j];
            std::string mean = format_number(cell.summary.mean, options.decimals);
            std::string std = format_number(cell.summary.std, options.decimals);
            if (!std::isnan(cell.infeasible_violation) && std::isinf(cell.summary.mean)) {
                // Not a bare inf: how many runs failed and how far from feasible they ended.
                mean = fmt::format("inf ({}/{} infeasible)", cell.summary.n - cell.feasible,
                                   cell.summary.n);
                if (cell.infeasible_violation > 0.0)
                    std = fmt::format("violation {}", format_number(cell.infeasible_violation, 1));
            }
            if (f != TableFormat::csv && any && cell.summary.mean == best) mean = bold(mean, f);
            cells.push_back(mean);
            cells.push_back(std);
            const stats::TestResult& test = options.wilcoxon_verdicts ? cell.wilcoxon : cell.t_test;
            cells.push_back(j == a.reference ? "NA" : verdict(test, f));
        }
        out += row(cells, f);
    }
    if (f == TableFormat::latex) out += latex_end();
    return out;
}

std::string summary_table(const Analysis& a, const TableOptions& options) {
    const TableFormat f = options.format;
    std::string out;
    const std::vector<std::string> head{
        "problem", "algorithm", "runs", "mean",     "std",
        "median",  "min",       "max",  "feasible", "violation of the infeasible"};
    if (f == TableFormat::latex) {
        out += latex_begin(options, "llrrrrrrrr") + row(head, f) + "\\midrule\n";
    } else {
        out += row(head, f);
        if (f == TableFormat::markdown)
            out += markdown_rule({'l', 'l', 'r', 'r', 'r', 'r', 'r', 'r', 'r', 'r'});
    }
    for (std::size_t p = 0; p < a.problems.size(); ++p)
        for (std::size_t j = 0; j < a.algorithms.size(); ++j) {
            const CellAnalysis& c = a.cells[p][j];
            const std::string percent = f == TableFormat::latex ? "\\%" : "%";
            out +=
                row({escape(a.problems[p], f), escape(a.algorithms[j], f),
                     std::to_string(c.summary.n), format_number(c.summary.mean, options.decimals),
                     format_number(c.summary.std, options.decimals),
                     format_number(c.summary.median, options.decimals),
                     format_number(c.summary.min, options.decimals),
                     format_number(c.summary.max, options.decimals),
                     std::isnan(c.success_rate)
                         ? std::string("n/a")
                         : fmt::format("{:.0f}{}", 100.0 * c.success_rate, percent),
                     std::isnan(c.infeasible_violation)
                         ? std::string()
                         : format_number(c.infeasible_violation, options.decimals)},
                    f);
        }
    if (f == TableFormat::latex) out += latex_end();
    return out;
}

std::string tests_table(const Analysis& a, const TableOptions& options) {
    const TableFormat f = options.format;
    std::string out;
    const std::vector<std::string> head{"problem", "algorithm",    "t",      "p (t-test)", "t-test",
                                        "W",       "p (Wilcoxon)", "method", "Wilcoxon",   "note"};
    if (f == TableFormat::latex) {
        out += latex_begin(options, "llrrcrrlcl") + row(head, f) + "\\midrule\n";
    } else {
        out += row(head, f);
        if (f == TableFormat::markdown)
            out += markdown_rule({'l', 'l', 'r', 'r', 'c', 'r', 'r', 'l', 'c', 'l'});
    }
    for (std::size_t p = 0; p < a.problems.size(); ++p)
        for (std::size_t j = 0; j < a.algorithms.size(); ++j) {
            if (j == a.reference) continue;
            const CellAnalysis& c = a.cells[p][j];
            std::string note = c.t_test.note;
            if (!c.wilcoxon.note.empty())
                note += (note.empty() ? "" : "; ") + std::string("Wilcoxon: ") + c.wilcoxon.note;
            out += row({escape(a.problems[p], f), escape(a.algorithms[j], f),
                        format_number(c.t_test.statistic, 3), p_value(c.t_test.p_value),
                        verdict(c.t_test, f), format_number(c.wilcoxon.statistic, 1),
                        p_value(c.wilcoxon.p_value), c.wilcoxon.method, verdict(c.wilcoxon, f),
                        escape(note, f)},
                       f);
        }
    if (f == TableFormat::latex) out += latex_end();
    return out;
}

std::string friedman_table(const Analysis& a, const TableOptions& options) {
    const TableFormat f = options.format;
    const stats::FriedmanResult& fr = a.friedman;
    std::string out;
    const std::vector<std::string> head{"algorithm", "average rank",    "z",
                                        "p",         "Holm adjusted p", "worse than the best"};
    if (f == TableFormat::latex) {
        out += latex_begin(options, "lrrrrc") + row(head, f) + "\\midrule\n";
    } else {
        out += row(head, f);
        if (f == TableFormat::markdown) out += markdown_rule({'l', 'r', 'r', 'r', 'r', 'c'});
    }
    for (std::size_t j = 0; j < a.algorithms.size(); ++j) {
        std::vector<std::string> cells{
            escape(a.algorithms[j], f),
            format_number(fr.average_ranks.empty() ? nan_value() : fr.average_ranks[j], 3)};
        const stats::HolmComparison* holm = nullptr;
        for (const auto& h : fr.holm)
            if (h.algorithm == j) holm = &h;
        if (holm) {
            cells.insert(cells.end(), {format_number(holm->z, 3), p_value(holm->p_value),
                                       p_value(holm->adjusted_p), holm->rejected ? "yes" : "no"});
        } else if (fr.note.empty() && j == fr.best) {
            cells.insert(cells.end(), {"", "", "", "best (control)"});
        } else {
            cells.insert(cells.end(), {"", "", "", ""});
        }
        out += row(cells, f);
    }
    if (f == TableFormat::latex) out += latex_end();
    if (!fr.note.empty()) {
        out += fmt::format("\nFriedman test: {}.\n", fr.note);
    } else if (f != TableFormat::csv) {
        out += fmt::format(
            "\nFriedman test over {} problems and {} algorithms (on the means): chi-square = {} "
            "(df {}), p = {}; Iman-Davenport F = {} (df {}, {}), p = {}. Holm's procedure "
            "compares each algorithm with the best-ranked one at alpha = {}.\n",
            fr.problems, fr.algorithms, format_number(fr.statistic, 3), fr.algorithms - 1,
            p_value(fr.p_value), format_number(fr.iman_davenport, 3), fr.algorithms - 1,
            (fr.algorithms - 1) * (fr.problems - 1), p_value(fr.iman_davenport_p), a.alpha);
    }
    return out;
}

std::string statistics_csv(const Analysis& a) {
    std::string out =
        "problem,algorithm,metric,runs,mean,std,median,min,max,feasible,success_rate,"
        "reference,t_statistic,t_p,t_test,wilcoxon_statistic,wilcoxon_p,wilcoxon_method,"
        "wilcoxon,friedman_rank,holm_adjusted_p,holm_rejected\n";
    auto number = [](double x) {
        if (std::isnan(x)) return std::string();
        if (std::isinf(x)) return std::string(x > 0 ? "inf" : "-inf");
        return fmt::format("{}", x);
    };
    for (std::size_t p = 0; p < a.problems.size(); ++p)
        for (std::size_t j = 0; j < a.algorithms.size(); ++j) {
            const CellAnalysis& c = a.cells[p][j];
            std::string holm_p, holm_rejected;
            for (const auto& h : a.friedman.holm)
                if (h.algorithm == j) {
                    holm_p = number(h.adjusted_p);
                    holm_rejected = h.rejected ? "true" : "false";
                }
            const std::vector<std::string> cells{a.problems[p],
                                                 a.algorithms[j],
                                                 a.metric,
                                                 std::to_string(c.summary.n),
                                                 number(c.summary.mean),
                                                 number(c.summary.std),
                                                 number(c.summary.median),
                                                 number(c.summary.min),
                                                 number(c.summary.max),
                                                 std::to_string(c.feasible),
                                                 number(c.success_rate),
                                                 a.algorithms[a.reference],
                                                 number(c.t_test.statistic),
                                                 number(c.t_test.p_value),
                                                 stats::to_string(c.t_test.verdict),
                                                 number(c.wilcoxon.statistic),
                                                 number(c.wilcoxon.p_value),
                                                 c.wilcoxon.method,
                                                 stats::to_string(c.wilcoxon.verdict),
                                                 a.friedman.average_ranks.empty()
                                                     ? std::string()
                                                     : number(a.friedman.average_ranks[j]),
                                                 holm_p,
                                                 holm_rejected};
            out += row(cells, TableFormat::csv);
        }
    return out;
}

}  // namespace starling
