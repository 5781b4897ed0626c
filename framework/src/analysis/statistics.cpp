#include "starling/analysis/statistics.hpp"

#include "starling/core/error.hpp"

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/fisher_f.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

namespace starling::stats {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double no_nan(double x) {
    return std::isnan(x) ? inf : x;
}

void require_pairs(std::span<const double> a, std::span<const double> b, const char* test) {
    if (a.size() != b.size())
        throw Error(std::string(test) + ": the two samples must have the same length (paired)");
}

Significance by_direction(double p, double alpha, bool other_larger) {
    if (!(p < alpha)) return Significance::no_difference;
    return other_larger ? Significance::reference_better : Significance::reference_worse;
}

// The difference other - reference, with two infinities of the same sign counting as equal.
double difference(double reference, double other) {
    reference = no_nan(reference);
    other = no_nan(other);
    if (std::isinf(reference) && std::isinf(other) && (reference > 0) == (other > 0)) return 0.0;
    return other - reference;
}

// Two-sided normal tail probability 2 P(Z > |z|).
double two_sided_normal(double z) {
    const boost::math::normal_distribution<double> normal;
    return 2.0 * boost::math::cdf(boost::math::complement(normal, std::abs(z)));
}

// Exact two-sided p-value of the signed-rank statistic W+ for n untied, non-zero differences:
// the null distribution counts the subsets of {1..n} whose sum is w, each of probability 2^-n.
double exact_signed_rank_p(std::size_t n, double w_plus) {
    const std::size_t max_sum = n * (n + 1) / 2;
    std::vector<double> count(max_sum + 1, 0.0);  // exact: counts stay below 2^53 for n < 50
    count[0] = 1.0;
    for (std::size_t rank = 1; rank <= n; ++rank)
        for (std::size_t s = max_sum; s >= rank; --s)
            count[s] += count[s - rank];
    const auto w = std::size_t(std::llround(w_plus));
    const double total = std::ldexp(1.0, int(n));
    double lower = 0.0, upper = 0.0;
    for (std::size_t s = 0; s <= max_sum; ++s) {
        if (s <= w) lower += count[s];
        if (s >= w) upper += count[s];
    }
    return std::min(1.0, 2.0 * std::min(lower, upper) / total);
}

}  // namespace

std::string to_string(Significance s) {
    switch (s) {
        case Significance::reference_better:
            return "D+";
        case Significance::reference_worse:
            return "D-";
        case Significance::no_difference:
            return "N";
        case Significance::not_applicable:
            return "NA";
    }
    return "NA";
}

Summary summarize(std::span<const double> values) {
    Summary s;
    s.n = values.size();
    if (values.empty()) {
        s.mean = s.std = s.median = s.min = s.max = nan;
        return s;
    }
    std::vector<double> sorted(values.begin(), values.end());
    for (double& v : sorted)
        v = no_nan(v);
    std::sort(sorted.begin(), sorted.end());
    s.min = sorted.front();
    s.max = sorted.back();
    const std::size_t half = sorted.size() / 2;
    s.median = sorted.size() % 2 ? sorted[half] : 0.5 * (sorted[half - 1] + sorted[half]);
    const bool finite =
        std::all_of(sorted.begin(), sorted.end(), [](double v) { return std::isfinite(v); });
    if (!finite) {
        const bool has_pos = sorted.back() == inf, has_neg = sorted.front() == -inf;
        s.mean = has_pos && has_neg ? nan : (has_pos ? inf : -inf);
        s.std = nan;
        return s;
    }
    // Two passes: the mean first, then the squared deviations from it (no cancellation).
    s.mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / double(s.n);
    if (s.n < 2) {
        s.std = nan;
        return s;
    }
    double squares = 0.0;
    for (double v : sorted)
        squares += (v - s.mean) * (v - s.mean);
    s.std = std::sqrt(squares / double(s.n - 1));
    return s;
}

TestResult paired_t_test(std::span<const double> reference, std::span<const double> other,
                         double alpha) {
    require_pairs(reference, other, "paired t-test");
    TestResult r;
    r.method = "paired t-test";
    r.n = reference.size();
    r.statistic = nan;
    r.p_value = nan;
    if (r.n < 2) {
        r.note = "fewer than two pairs";
        return r;
    }
    std::vector<double> d(r.n);
    for (std::size_t i = 0; i < r.n; ++i) {
        if (!std::isfinite(reference[i]) || !std::isfinite(other[i])) {
            r.note = "infinite values (see the Wilcoxon test)";
            return r;
        }
        d[i] = other[i] - reference[i];
    }
    const Summary s = summarize(d);
    if (s.std == 0.0) {
        // Every difference is the same: either no difference at all, or a certain one.
        if (s.mean == 0.0) {
            r.statistic = 0.0;
            r.p_value = 1.0;
            r.verdict = Significance::no_difference;
            r.note = "all differences zero";
        } else {
            r.statistic = s.mean > 0 ? inf : -inf;
            r.p_value = 0.0;
            r.verdict = by_direction(0.0, alpha, s.mean > 0);
            r.note = "all differences equal";
        }
        return r;
    }
    r.statistic = s.mean / (s.std / std::sqrt(double(r.n)));
    const boost::math::students_t_distribution<double> t(double(r.n - 1));
    r.p_value = 2.0 * boost::math::cdf(boost::math::complement(t, std::abs(r.statistic)));
    r.verdict = by_direction(r.p_value, alpha, s.mean > 0);
    return r;
}

std::vector<double> average_ranks(std::span<const double> values) {
    std::vector<std::size_t> order(values.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return no_nan(values[a]) < no_nan(values[b]);
    });
    std::vector<double> ranks(values.size());
    for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i;
        while (j + 1 < order.size() && no_nan(values[order[j + 1]]) == no_nan(values[order[i]]))
            ++j;
        const double shared = 0.5 * double(i + j) + 1.0;  // mean of ranks i+1 .. j+1
        for (std::size_t t = i; t <= j; ++t)
            ranks[order[t]] = shared;
        i = j + 1;
    }
    return ranks;
}

// About 65 lines, kept whole: the test as the textbook states it, in order (differences, zeros
// dropped, signed ranks with ties averaged, then the exact distribution for small n without
// ties, or the normal approximation with its tie and continuity corrections), each step a few
// lines.
TestResult wilcoxon_signed_rank(std::span<const double> reference, std::span<const double> other,
                                double alpha) {
    require_pairs(reference, other, "Wilcoxon signed-rank test");
    TestResult r;
    r.statistic = nan;
    r.p_value = nan;
    std::vector<double> d;
    std::size_t zeros = 0;
    for (std::size_t i = 0; i < reference.size(); ++i) {
        const double di = difference(reference[i], other[i]);
        if (di == 0.0)
            ++zeros;
        else
            d.push_back(di);
    }
    r.n = d.size();
    if (reference.empty()) {
        r.note = "no pairs";
        return r;
    }
    if (d.empty()) {
        r.statistic = 0.0;
        r.p_value = 1.0;
        r.verdict = Significance::no_difference;
        r.method = "exact";
        r.note = "all differences zero";
        return r;
    }
    std::vector<double> magnitude(d.size());
    for (std::size_t i = 0; i < d.size(); ++i)
        magnitude[i] = std::abs(d[i]);
    const std::vector<double> ranks = average_ranks(magnitude);
    double w_plus = 0.0, w_minus = 0.0;
    for (std::size_t i = 0; i < d.size(); ++i)
        (d[i] > 0 ? w_plus : w_minus) += ranks[i];
    r.statistic = std::min(w_plus, w_minus);

    // Tie groups among the magnitudes: sizes t of each group with t > 1.
    std::vector<double> sorted = magnitude;
    std::sort(sorted.begin(), sorted.end());
    double tie_term = 0.0;  // sum of t^3 - t
    for (std::size_t i = 0; i < sorted.size();) {
        std::size_t j = i;
        while (j + 1 < sorted.size() && sorted[j + 1] == sorted[i])
            ++j;
        const double t = double(j - i + 1);
        tie_term += t * t * t - t;
        i = j + 1;
    }
    const double n = double(r.n);
    if (r.n < 50 && tie_term == 0.0 && zeros == 0) {
        r.method = "exact";
        r.p_value = exact_signed_rank_p(r.n, w_plus);
    } else {
        r.method = "normal approximation";
        const double mean = n * (n + 1.0) / 4.0;
        const double sd = std::sqrt(n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - tie_term / 48.0);
        const double distance = std::abs(w_plus - mean);
        // Continuity correction: half a unit towards the mean, never past it.
        const double z = sd > 0 ? std::max(0.0, distance - 0.5) / sd : 0.0;
        r.p_value = std::min(1.0, two_sided_normal(z));
        if (zeros) r.note = std::to_string(zeros) + " zero differences dropped";
    }
    r.verdict = by_direction(r.p_value, alpha, w_plus > w_minus);
    return r;
}

namespace {

// sum of t (t^2 - 1) over the groups of t tied ranks in one problem's row (the Friedman
// statistic's correction for ties).
double tie_sum(std::vector<double> ranks) {
    std::sort(ranks.begin(), ranks.end());
    double sum = 0.0;
    for (std::size_t i = 0; i < ranks.size();) {
        std::size_t j = i;
        while (j + 1 < ranks.size() && ranks[j + 1] == ranks[i])
            ++j;
        const double t = double(j - i + 1);
        sum += t * (t * t - 1.0);
        i = j + 1;
    }
    return sum;
}

// Holm's step-down procedure for the k - 1 comparisons with the control, the algorithm of the
// best average rank (Demsar 2006, 3.2.2), by p-value.
std::vector<HolmComparison> holm_against_best(const FriedmanResult& f, double alpha) {
    const double N = double(f.problems), k = double(f.algorithms);
    const double standard_error = std::sqrt(k * (k + 1.0) / (6.0 * N));
    std::vector<HolmComparison> holm;
    for (std::size_t j = 0; j < f.algorithms; ++j) {
        if (j == f.best) continue;
        HolmComparison c;
        c.algorithm = j;
        c.z = (f.average_ranks[j] - f.average_ranks[f.best]) / standard_error;
        c.p_value = two_sided_normal(c.z);
        holm.push_back(c);
    }
    std::stable_sort(
        holm.begin(), holm.end(),
        [](const HolmComparison& a, const HolmComparison& b) { return a.p_value < b.p_value; });
    const double m = double(holm.size());
    double running = 0.0;
    for (std::size_t i = 0; i < holm.size(); ++i) {
        running = std::max(running, std::min(1.0, (m - double(i)) * holm[i].p_value));
        holm[i].adjusted_p = running;
        holm[i].rejected = running < alpha;
    }
    return holm;
}

}  // namespace

FriedmanResult friedman_test(const std::vector<std::vector<double>>& values, double alpha) {
    FriedmanResult f;
    f.problems = values.size();
    f.algorithms = values.empty() ? 0 : values.front().size();
    for (const auto& row : values)
        if (row.size() != f.algorithms)
            throw Error("Friedman test: every problem needs one value per algorithm");
    f.average_ranks.assign(f.algorithms, nan);
    f.statistic = f.p_value = f.iman_davenport = f.iman_davenport_p = nan;
    if (f.problems < 2 || f.algorithms < 2) {
        f.note = "needs at least two problems and two algorithms";
        return f;
    }
    const double N = double(f.problems), k = double(f.algorithms);
    std::vector<double> rank_sums(f.algorithms, 0.0);
    double tie_term = 0.0;
    for (const auto& row : values) {
        const std::vector<double> ranks = average_ranks(row);
        for (std::size_t j = 0; j < f.algorithms; ++j)
            rank_sums[j] += ranks[j];
        tie_term += tie_sum(ranks);
    }
    for (std::size_t j = 0; j < f.algorithms; ++j)
        f.average_ranks[j] = rank_sums[j] / N;
    f.best = std::size_t(std::min_element(f.average_ranks.begin(), f.average_ranks.end()) -
                         f.average_ranks.begin());

    const double correction = 1.0 - tie_term / (k * (k * k - 1.0) * N);
    double sum_squares = 0.0;
    for (double s : rank_sums)
        sum_squares += s * s;
    if (correction <= 0.0) {
        f.statistic = 0.0;
        f.p_value = 1.0;
        f.note = "every algorithm tied on every problem";
    } else {
        f.statistic = (12.0 / (k * N * (k + 1.0)) * sum_squares - 3.0 * N * (k + 1.0)) / correction;
        f.statistic = std::max(0.0, f.statistic);  // rounding can leave -1e-15
        const boost::math::chi_squared_distribution<double> chi2(k - 1.0);
        f.p_value = boost::math::cdf(boost::math::complement(chi2, f.statistic));
    }
    const double denominator = N * (k - 1.0) - f.statistic;
    if (denominator <= 0.0) {
        f.iman_davenport = inf;
        f.iman_davenport_p = 0.0;
    } else {
        f.iman_davenport = (N - 1.0) * f.statistic / denominator;
        const boost::math::fisher_f_distribution<double> F(k - 1.0, (k - 1.0) * (N - 1.0));
        f.iman_davenport_p = boost::math::cdf(boost::math::complement(F, f.iman_davenport));
    }

    f.holm = holm_against_best(f, alpha);
    return f;
}

}  // namespace starling::stats
