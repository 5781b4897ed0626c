// Each statistic against published or independently computed values. "scipy" below means
// /usr/bin/python3 with Debian 12's python3-scipy 1.10.1, run once by hand; the calls are given
// so anyone can recompute them.

#include "starling/analysis/statistics.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

using namespace starling;
using namespace starling::stats;
using Catch::Detail::Approx;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Student's sleep data (Cushny & Peebles 1905, analysed by "Student" 1908; R's `sleep`): extra
// hours of sleep with drug 1 and drug 2 for the same ten patients.
const std::vector<double> drug1{0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
const std::vector<double> drug2{1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};

}  // namespace

TEST_CASE("summary: mean, sample std, median, min, max", "[experiments][statistics]") {
    // numpy: mean, std(ddof=1), median of a = [12.1, 9.8, ...]
    const std::vector<double> a{12.1, 9.8,  11.4, 10.3, 13.2, 8.7,
                                10.9, 12.6, 9.1,  11.8, 10.0, 12.9};
    const Summary s = summarize(a);
    CHECK(s.n == 12);
    CHECK(s.mean == Approx(11.066666666666665).epsilon(1e-14));
    CHECK(s.std == Approx(1.5017161899478593).epsilon(1e-13));
    CHECK(s.median == Approx(11.15));
    CHECK(s.min == 8.7);
    CHECK(s.max == 13.2);
    const Summary odd = summarize(std::vector<double>{3, 1, 2});
    CHECK(odd.median == 2);
    CHECK(odd.std == Approx(1.0));
    CHECK(std::isnan(summarize(std::vector<double>{5}).std));
    CHECK(std::isnan(summarize(std::vector<double>{}).mean));
    // An infinite value: the mean is infinite, the std undefined; order statistics still exist.
    const Summary failed = summarize(std::vector<double>{1, inf, 3});
    CHECK(failed.mean == inf);
    CHECK(std::isnan(failed.std));
    CHECK(failed.median == 3);
    CHECK(failed.max == inf);
}

TEST_CASE("paired t-test: Student's sleep data", "[experiments][statistics]") {
    // R: t.test(extra ~ group, data = sleep, paired = TRUE) gives t = -4.0621, df = 9,
    // p-value = 0.002833 (R's documentation of `sleep`). scipy.stats.ttest_rel(drug2, drug1):
    // statistic 4.062127683382037, pvalue 0.00283289019738427.
    const TestResult t = paired_t_test(drug1, drug2, 0.05);
    CHECK(t.n == 10);
    CHECK(t.statistic == Approx(4.062127683382037).epsilon(1e-12));
    CHECK(t.p_value == Approx(0.00283289019738427).epsilon(1e-9));
    // drug2 (the other) is larger: minimising, the reference (drug1) is better.
    CHECK(t.verdict == Significance::reference_better);
    CHECK(to_string(t.verdict) == "D+");
    // Swapped, the reference is the worse one.
    const TestResult swapped = paired_t_test(drug2, drug1, 0.05);
    CHECK(swapped.statistic == Approx(-4.062127683382037).epsilon(1e-12));
    CHECK(swapped.verdict == Significance::reference_worse);
    CHECK(to_string(swapped.verdict) == "D-");
    // At alpha = 0.001 the same difference is not significant.
    CHECK(paired_t_test(drug1, drug2, 0.001).verdict == Significance::no_difference);
}

TEST_CASE("paired t-test: a second sample and the edge cases", "[experiments][statistics]") {
    const std::vector<double> a{12.1, 9.8,  11.4, 10.3, 13.2, 8.7,
                                10.9, 12.6, 9.1,  11.8, 10.0, 12.9};
    const std::vector<double> b{12.9, 9.1,   13.0, 11.2, 14.9,  8.9,
                                12.3, 13.45, 9.6,  13.7, 10.35, 12.75};
    // scipy.stats.ttest_rel(b, a): statistic 3.424791456988343, pvalue 0.0056750080398331355.
    const TestResult t = paired_t_test(a, b);
    CHECK(t.statistic == Approx(3.424791456988343).epsilon(1e-12));
    CHECK(t.p_value == Approx(0.0056750080398331355).epsilon(1e-9));

    // Identical samples: no difference at all.
    const TestResult same = paired_t_test(a, a);
    CHECK(same.verdict == Significance::no_difference);
    CHECK(same.p_value == 1.0);
    // Every difference the same non-zero value: zero variance, a certain difference.
    std::vector<double> shifted = a;
    for (double& v : shifted)
        v += 2.0;
    const TestResult certain = paired_t_test(a, shifted);
    CHECK(certain.verdict == Significance::reference_better);
    CHECK(certain.p_value == 0.0);
    // One pair, or infinite values: not applicable.
    CHECK(paired_t_test(std::vector<double>{1}, std::vector<double>{2}).verdict ==
          Significance::not_applicable);
    std::vector<double> failed = b;
    failed[3] = inf;
    const TestResult undefined = paired_t_test(a, failed);
    CHECK(undefined.verdict == Significance::not_applicable);
    CHECK(to_string(undefined.verdict) == "NA");
    CHECK_THAT(undefined.note, Catch::Contains("infinite"));
    CHECK_THROWS(paired_t_test(a, std::vector<double>{1, 2}));
}

TEST_CASE("Wilcoxon signed-rank: exact p-value without ties", "[experiments][statistics]") {
    const std::vector<double> a{12.1, 9.8,  11.4, 10.3, 13.2, 8.7,
                                10.9, 12.6, 9.1,  11.8, 10.0, 12.9};
    const std::vector<double> b{12.9, 9.1,   13.0, 11.2, 14.9,  8.9,
                                12.3, 13.45, 9.6,  13.7, 10.35, 12.75};
    // scipy.stats.wilcoxon(b, a, mode='exact'): statistic 6.0, pvalue 0.0068359375 (= 28/4096).
    const TestResult w = wilcoxon_signed_rank(a, b);
    CHECK(w.method == "exact");
    CHECK(w.n == 12);
    CHECK(w.statistic == 6.0);
    CHECK(w.p_value == Approx(0.0068359375).epsilon(1e-12));
    CHECK(w.verdict == Significance::reference_better);
    // Textbook: with n = 5 all differences of one sign, the exact two-sided p is 2/32 = 0.0625,
    // so five runs can never be significant at 0.05.
    const TestResult five = wilcoxon_signed_rank(std::vector<double>{1, 2, 3, 4, 5},
                                                 std::vector<double>{2, 4, 6, 8, 10});
    CHECK(five.p_value == Approx(0.0625));
    CHECK(five.verdict == Significance::no_difference);
}

TEST_CASE("Wilcoxon signed-rank: normal approximation with ties and zeros",
          "[experiments][statistics]") {
    // The sleep data has a zero difference and ties. R: wilcox.test(extra ~ group, data = sleep,
    // paired = TRUE) gives V = 0, p-value = 0.009091 (normal approximation, continuity
    // correction). scipy.stats.wilcoxon(drug2, drug1, zero_method='wilcox', correction=True,
    // mode='approx'): statistic 0.0, pvalue 0.009090698015925054.
    const TestResult w = wilcoxon_signed_rank(drug1, drug2);
    CHECK(w.method == "normal approximation");
    CHECK(w.n == 9);
    CHECK(w.statistic == 0.0);
    CHECK(w.p_value == Approx(0.009090698015925054).epsilon(1e-10));
    CHECK(w.verdict == Significance::reference_better);

    // Sixty pairs (more than the exact limit), with one zero and ties:
    //   x_i = (i*37 % 61) / 7,  y_i = x_i + ((i*53 % 59) - 25) / 10 + 0.3,  i = 0..59
    // scipy.stats.wilcoxon(y, x, zero_method='wilcox', correction=True, mode='approx'):
    // statistic 542.5, pvalue 0.009837731511540958.
    std::vector<double> x, y;
    for (int i = 0; i < 60; ++i) {
        x.push_back(double(i * 37 % 61) / 7.0);
        y.push_back(x.back() + double((i * 53 % 59) - 25) / 10.0 + 0.3);
    }
    const TestResult large = wilcoxon_signed_rank(x, y);
    CHECK(large.method == "normal approximation");
    CHECK(large.n == 59);
    CHECK(large.statistic == 542.5);
    CHECK(large.p_value == Approx(0.009837731511540958).epsilon(1e-10));
}

TEST_CASE("Wilcoxon signed-rank: infinite values are ranks, not errors",
          "[experiments][statistics]") {
    // Both runs failed (inf, inf): a zero difference. A failed run against a finite one: the
    // largest difference. So a method that fails where the reference succeeds is worse.
    const std::vector<double> reference{1, 2, 3, 4, 5, 6, 7, 8, inf};
    const std::vector<double> other{inf, inf, inf, inf, inf, inf, inf, inf, inf};
    const TestResult w = wilcoxon_signed_rank(reference, other);
    CHECK(w.n == 8);
    CHECK(w.statistic == 0.0);
    CHECK(w.verdict == Significance::reference_better);
    const TestResult all_zero = wilcoxon_signed_rank(other, other);
    CHECK(all_zero.verdict == Significance::no_difference);
    CHECK(all_zero.p_value == 1.0);
}

TEST_CASE("average ranks share tied positions", "[experiments][statistics]") {
    // scipy.stats.rankdata([3, 1, 4, 1, 5]) = [3, 1.5, 4, 1.5, 5]
    const auto r = average_ranks(std::vector<double>{3, 1, 4, 1, 5});
    CHECK(r == std::vector<double>{3, 1.5, 4, 1.5, 5});
    const auto with_inf = average_ranks(std::vector<double>{inf, 2, inf, std::nan("")});
    CHECK(with_inf == std::vector<double>{3, 1, 3, 3});  // NaN reads as +inf
}

TEST_CASE("Friedman test with Holm's post-hoc procedure", "[experiments][statistics]") {
    // The means of the paper's table 1 (scenarios x SPSO, PSO, theta-PSO, QPSO).
    const std::vector<std::vector<double>> table1{
        {4683, 4683, 4643, 4826}, {4699, 5059, 5006, 5958}, {5486, 5761, 5766, 7470},
        {4994, 5781, 5794, 7120}, {5441, 5476, 5518, 5508}, {5362, 5514, 5486, 5474},
        {5778, 5838, 5800, 5965}, {6006, 6396, 6368, 8093}};
    // scipy.stats.friedmanchisquare(*columns): statistic 14.696202531645557 (tie-corrected),
    // pvalue 0.002095559412279772. Average ranks (scipy.stats.rankdata per row, then mean):
    // [1.1875, 2.6875, 2.5, 3.625]. Iman-Davenport F = (N-1) chi2 / (N (k-1) - chi2) =
    // 11.057142857142834, scipy.stats.f.sf(F, 3, 21) = 0.00014514859060914465.
    const FriedmanResult f = friedman_test(table1, 0.05);
    REQUIRE(f.note.empty());
    CHECK(f.problems == 8);
    CHECK(f.algorithms == 4);
    CHECK(f.average_ranks == std::vector<double>{1.1875, 2.6875, 2.5, 3.625});
    CHECK(f.statistic == Approx(14.696202531645557).epsilon(1e-12));
    CHECK(f.p_value == Approx(0.002095559412279772).epsilon(1e-9));
    CHECK(f.iman_davenport == Approx(11.057142857142834).epsilon(1e-10));
    CHECK(f.iman_davenport_p == Approx(0.00014514859060914465).epsilon(1e-8));
    CHECK(f.best == 0);

    // Holm against the best (SPSO), computed independently in Python: z = (R_j - R_0) /
    // sqrt(k (k+1) / (6 N)), p = 2 scipy.stats.norm.sf(|z|), sorted, adjusted
    // p_(i) = max_{l <= i} min(1, (m - l) p_(l)) with m = 3 and l from 0.
    REQUIRE(f.holm.size() == 3);
    CHECK(f.holm[0].algorithm == 3);
    CHECK(f.holm[0].z == Approx(3.7761587625522317).epsilon(1e-12));
    CHECK(f.holm[0].p_value == Approx(0.00015926549761555652).epsilon(1e-9));
    CHECK(f.holm[0].adjusted_p == Approx(0.00047779649284666957).epsilon(1e-9));
    CHECK(f.holm[1].algorithm == 1);
    CHECK(f.holm[1].z == Approx(2.32379000772445).epsilon(1e-12));
    CHECK(f.holm[1].adjusted_p == Approx(0.04027350310069268).epsilon(1e-9));
    CHECK(f.holm[2].algorithm == 2);
    CHECK(f.holm[2].p_value == Approx(0.042020581790408885).epsilon(1e-9));
    CHECK(f.holm[2].adjusted_p == Approx(0.042020581790408885).epsilon(1e-9));
    for (const auto& h : f.holm)
        CHECK(h.rejected);
    // At alpha = 0.01 only QPSO stays significantly worse.
    const FriedmanResult strict = friedman_test(table1, 0.01);
    CHECK(strict.holm[0].rejected);
    CHECK_FALSE(strict.holm[1].rejected);
    CHECK_FALSE(strict.holm[2].rejected);
}

TEST_CASE("Friedman test: degenerate inputs", "[experiments][statistics]") {
    CHECK_FALSE(friedman_test({{1, 2, 3}}).note.empty());  // one problem
    CHECK_FALSE(friedman_test({{1}, {2}}).note.empty());   // one algorithm
    CHECK_THROWS(friedman_test({{1, 2}, {1, 2, 3}}));
    const FriedmanResult tied = friedman_test({{1, 1, 1}, {2, 2, 2}});
    CHECK(tied.statistic == 0.0);
    CHECK(tied.p_value == 1.0);
}
