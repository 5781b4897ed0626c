#include "starling/analysis/analysis.hpp"

#include "starling/core/error.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace starling {

Analysis analyze(const results::ResultSet& results, const AnalysisOptions& options) {
    Analysis a;
    a.problems = results.problems;
    a.algorithms = results.algorithms;
    a.metric = results.metric;
    const nlohmann::json statistics =
        results.manifest["experiment"].value("statistics", nlohmann::json::object());
    std::string reference = options.reference;
    if (reference.empty()) reference = statistics.value("reference", std::string());
    a.reference = reference.empty() ? 0 : results.algorithm_index(reference);
    a.alpha = options.alpha ? *options.alpha : statistics.value("alpha", 0.05);
    if (!(a.alpha > 0 && a.alpha < 1))
        throw Error(fmt::format("alpha must be in (0, 1), got {}", a.alpha));

    a.cells.assign(a.problems.size(), std::vector<CellAnalysis>(a.algorithms.size()));
    std::vector<std::vector<double>> means(a.problems.size(),
                                           std::vector<double>(a.algorithms.size()));
    std::vector<double> reference_values, other_values;
    for (std::size_t p = 0; p < a.problems.size(); ++p) {
        for (std::size_t j = 0; j < a.algorithms.size(); ++j) {
            CellAnalysis& cell = a.cells[p][j];
            const std::vector<double> sample = results.sample(p, j);
            cell.summary = stats::summarize(sample);
            a.missing_runs += results.runs - sample.size();
            double violation_sum = 0.0;
            std::size_t infeasible = 0;
            for (std::size_t r = 0; r < results.runs; ++r) {
                if (!results.present[p][j][r]) continue;
                if (results.feasible[p][j][r]) {
                    ++cell.feasible;
                } else {
                    ++infeasible;
                    violation_sum += results.violations[p][j][r];
                }
            }
            cell.infeasible_violation = infeasible ? violation_sum / double(infeasible)
                                                   : std::numeric_limits<double>::quiet_NaN();
            cell.success_rate = sample.empty() ? std::numeric_limits<double>::quiet_NaN()
                                               : double(cell.feasible) / double(sample.size());
            means[p][j] = cell.summary.mean;
            if (j == a.reference) {
                cell.t_test.note = cell.wilcoxon.note = "reference";
                cell.t_test.statistic = cell.t_test.p_value = std::nan("");
                cell.wilcoxon.statistic = cell.wilcoxon.p_value = std::nan("");
                continue;
            }
            results.paired(p, a.reference, j, reference_values, other_values);
            cell.t_test = stats::paired_t_test(reference_values, other_values, a.alpha);
            cell.wilcoxon = stats::wilcoxon_signed_rank(reference_values, other_values, a.alpha);
        }
    }
    a.friedman = stats::friedman_test(means, a.alpha);
    return a;
}

}  // namespace starling
