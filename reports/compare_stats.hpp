// Statistics of the tuner tournament (`auvtune compare`): quantiles, ranks with ties, and
// the two rank tests used for the pairwise verdicts, implemented here so that the tables
// need no outside tool.
//
// - Mann–Whitney U (two independent samples: two stochastic tuners over their seeds; the
//   seeds of different tuners are unrelated, so the samples are not paired). Exact
//   distribution when there are no ties and n1·n2 is small, else the normal
//   approximation with the tie correction and a continuity correction of 0.5.
// - Wilcoxon signed-rank, one sample against a constant (a stochastic tuner against a
//   deterministic one, whose result is one exact number): zero differences are dropped
//   (Wilcoxon's convention); exact distribution without ties for n <= 25, else normal
//   approximation with tie correction and continuity correction.
// Both p-values are two-sided.
#pragma once

#include <vector>

namespace auvtune::stats {

// Linear-interpolation quantile (R's type 7) of the finite values; NaN if there are none.
double quantile(std::vector<double> values, double q);
inline double median(const std::vector<double>& values) { return quantile(values, 0.5); }

// Ranks 1..n, ties get the mean of the ranks they span (+inf sorts last).
std::vector<double> average_ranks(const std::vector<double>& values);

struct TestResult {
  double p_value = 1.0;
  double statistic = 0.0;  // U of the first sample, or W+ of the differences
  bool exact = false;      // exact distribution (true) or normal approximation
  int n1 = 0, n2 = 0;      // sample sizes used (for the one-sample test: non-zero differences, 0)
};

// Two-sided Mann–Whitney U test of x against y. Empty sample: p = 1.
TestResult mann_whitney_u(const std::vector<double>& x, const std::vector<double>& y);

// Two-sided Wilcoxon signed-rank test of the median of x against `centre`.
TestResult wilcoxon_signed_rank(const std::vector<double>& x, double centre);

}  // namespace auvtune::stats
