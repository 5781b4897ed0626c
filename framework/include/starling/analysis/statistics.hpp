#pragma once
// Statistics for comparing optimisers on minimisation results: summaries, the paired t-test the
// paper uses (D+ / D- / N / NA), the Wilcoxon signed-rank test, and the Friedman test over
// problems with Holm's post-hoc procedure against the best-ranked algorithm.
//
// Distributions come from Boost.Math; nothing here approximates a special function by hand.
// docs/experiments.md ("Statistics") states every convention below with its source.
//
// Conventions:
// - Lower is better everywhere (fitness and error are minimised; rank 1 is the best).
// - A comparison is always "other against reference", paired by run index:
//   D+  the reference is significantly better (the other's values are larger),
//   D-  the reference is significantly worse,
//   N   no significant difference at alpha,
//   NA  not applicable (the reference itself, fewer than two pairs, or undefined values).
// - NaN never enters a test: it is read as +inf, like a NaN fitness (see problem.hpp).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace starling::stats {

enum class Significance { reference_better, reference_worse, no_difference, not_applicable };
// "D+", "D-", "N", "NA", as in the paper's tables.
std::string to_string(Significance s);

struct Summary {
    std::size_t n = 0;
    double mean = 0.0;    // +inf when any value is +inf
    double std = 0.0;     // sample standard deviation (n - 1); NaN for n < 2 or infinite values
    double median = 0.0;  // of the sorted values (mean of the two middle ones for even n)
    double min = 0.0;
    double max = 0.0;
};
// Summary of a sample; all fields NaN (n = 0) when it is empty.
Summary summarize(std::span<const double> values);

struct TestResult {
    std::size_t n = 0;       // pairs used (Wilcoxon: pairs with a non-zero difference)
    double statistic = 0.0;  // t, or Wilcoxon's T = min(W+, W-); NaN when not computed
    double p_value = 1.0;    // two-sided; NaN when not computed
    Significance verdict = Significance::not_applicable;
    std::string method;  // "exact", "normal approximation", ...
    std::string note;    // why the verdict is NA, or a remark ("all differences zero")
};

// Student's paired t-test of other - reference, two-sided, at level alpha.
// Zero variance of the differences: all equal to zero gives N (p = 1); all equal to c != 0 gives
// t = +-inf, p = 0, and D+ or D- by the sign of c. Any non-finite value gives NA (a mean and a
// variance of infinite values do not exist); the Wilcoxon test still answers in that case.
TestResult paired_t_test(std::span<const double> reference, std::span<const double> other,
                         double alpha = 0.05);

// Wilcoxon's signed-rank test of other - reference, two-sided, at level alpha. Zero differences
// are dropped (Wilcoxon's method); two infinite values of the same sign are a zero difference
// (both runs failed alike), a finite and an infinite value the largest difference. With fewer
// than 50 remaining pairs and no ties and no zeros the p-value is exact (the null distribution
// of W+ by counting); otherwise the normal approximation with the tie correction of the variance
// and a continuity correction of 0.5. This is what R's wilcox.test(paired = TRUE) does.
TestResult wilcoxon_signed_rank(std::span<const double> reference, std::span<const double> other,
                                double alpha = 0.05);

// Ranks of values, 1 for the smallest, ties sharing the mean of their ranks.
std::vector<double> average_ranks(std::span<const double> values);

struct HolmComparison {
    std::size_t algorithm = 0;  // column index
    double z = 0.0;             // (R_j - R_best) / sqrt(k (k + 1) / (6 N))
    double p_value = 1.0;       // two-sided, unadjusted
    double adjusted_p = 1.0;    // Holm's step-down adjusted p-value
    bool rejected = false;      // adjusted_p < alpha: significantly worse than the best
};

struct FriedmanResult {
    std::size_t problems = 0;           // N (blocks)
    std::size_t algorithms = 0;         // k (treatments)
    std::vector<double> average_ranks;  // per algorithm, 1 = best
    double statistic = 0.0;             // Friedman's chi-square, with the correction for ties
    double p_value = 1.0;               // chi-square with k - 1 degrees of freedom
    double iman_davenport = 0.0;        // F = (N - 1) chi2 / (N (k - 1) - chi2)
    double iman_davenport_p = 1.0;      // F with k - 1 and (k - 1)(N - 1) degrees of freedom
    std::size_t best = 0;               // the algorithm with the lowest average rank (the control)
    std::vector<HolmComparison> holm;   // every other algorithm against the best, by p-value
    std::string note;                   // set when the test could not be computed
};

// values[problem][algorithm]: one number per problem and algorithm (the mean result, say).
// Needs at least two problems and two algorithms, and a rectangular table.
FriedmanResult friedman_test(const std::vector<std::vector<double>>& values, double alpha = 0.05);

}  // namespace starling::stats
