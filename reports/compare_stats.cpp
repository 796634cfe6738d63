#include "reports/compare_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace auvtune::stats {

double quantile(std::vector<double> values, double q) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
               values.end());
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double h = (static_cast<double>(values.size()) - 1.0) * q;
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

std::vector<double> average_ranks(const std::vector<double>& values) {
  const size_t n = values.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return values[a] < values[b]; });
  std::vector<double> ranks(n);
  for (size_t i = 0; i < n;) {
    size_t j = i;
    while (j + 1 < n && values[order[j + 1]] == values[order[i]]) ++j;
    const double r = 0.5 * static_cast<double>(i + j) + 1.0;
    for (size_t k = i; k <= j; ++k) ranks[order[k]] = r;
    i = j + 1;
  }
  return ranks;
}

namespace {

// Σ (t³ − t) over the tie groups of `values`.
double tie_sum(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  double sum = 0;
  for (size_t i = 0; i < values.size();) {
    size_t j = i;
    while (j + 1 < values.size() && values[j + 1] == values[i]) ++j;
    const double t = static_cast<double>(j - i + 1);
    sum += t * t * t - t;
    i = j + 1;
  }
  return sum;
}

double two_sided_normal(double deviation, double sd) {
  if (!(sd > 0)) return 1.0;
  const double z = std::max(0.0, std::fabs(deviation) - 0.5) / sd;
  return std::min(1.0, std::erfc(z / std::sqrt(2.0)));
}

}  // namespace

TestResult mann_whitney_u(const std::vector<double>& x, const std::vector<double>& y) {
  TestResult r;
  r.n1 = static_cast<int>(x.size());
  r.n2 = static_cast<int>(y.size());
  if (x.empty() || y.empty()) return r;
  std::vector<double> all(x);
  all.insert(all.end(), y.begin(), y.end());
  const std::vector<double> ranks = average_ranks(all);
  double r1 = 0;
  for (size_t i = 0; i < x.size(); ++i) r1 += ranks[i];
  const double n1 = r.n1, n2 = r.n2, n = n1 + n2;
  const double u = r1 - n1 * (n1 + 1) / 2;
  r.statistic = u;
  const double ties = tie_sum(all);
  if (ties == 0 && r.n1 * r.n2 <= 400) {
    // count[k] = number of arrangements with U = k: f(a, b) = f(a−1, b)(U − b) + f(a, b−1)(U).
    const int m1 = r.n1, m2 = r.n2, umax = m1 * m2;
    std::vector<std::vector<std::vector<double>>> f(m1 + 1, std::vector<std::vector<double>>(m2 + 1));
    for (int a = 0; a <= m1; ++a)
      for (int b = 0; b <= m2; ++b) {
        f[a][b].assign(a * b + 1, 0.0);
        if (a == 0 || b == 0) {
          f[a][b][0] = 1.0;
          continue;
        }
        for (int k = 0; k <= a * b; ++k) {
          double c = 0;
          if (k - b >= 0 && k - b <= (a - 1) * b) c += f[a - 1][b][k - b];
          if (k <= a * (b - 1)) c += f[a][b - 1][k];
          f[a][b][k] = c;
        }
      }
    const std::vector<double>& dist = f[m1][m2];
    const double total = std::accumulate(dist.begin(), dist.end(), 0.0);
    const int uk = static_cast<int>(std::lround(u));
    double le = 0, ge = 0;
    for (int k = 0; k <= umax; ++k) {
      if (k <= uk) le += dist[k];
      if (k >= uk) ge += dist[k];
    }
    r.p_value = std::min(1.0, 2.0 * std::min(le, ge) / total);
    r.exact = true;
    return r;
  }
  const double mu = n1 * n2 / 2;
  const double var = n1 * n2 / 12 * ((n + 1) - ties / (n * (n - 1)));
  r.p_value = two_sided_normal(u - mu, std::sqrt(std::max(var, 0.0)));
  return r;
}

TestResult wilcoxon_signed_rank(const std::vector<double>& x, double centre) {
  TestResult r;
  std::vector<double> d;
  for (double v : x)
    if (v - centre != 0.0) d.push_back(v - centre);
  r.n1 = static_cast<int>(d.size());
  if (d.empty()) return r;
  std::vector<double> a(d.size());
  for (size_t i = 0; i < d.size(); ++i) a[i] = std::fabs(d[i]);
  const std::vector<double> ranks = average_ranks(a);
  double w = 0;
  for (size_t i = 0; i < d.size(); ++i)
    if (d[i] > 0) w += ranks[i];
  r.statistic = w;
  const double n = static_cast<double>(d.size());
  const double ties = tie_sum(a);
  if (ties == 0 && d.size() <= 25) {
    // Number of subsets of {1..n} with each sum.
    const int m = static_cast<int>(d.size()), smax = m * (m + 1) / 2;
    std::vector<double> count(smax + 1, 0.0);
    count[0] = 1;
    for (int k = 1; k <= m; ++k)
      for (int s = smax; s >= k; --s) count[s] += count[s - k];
    const double total = std::ldexp(1.0, m);
    const int wk = static_cast<int>(std::lround(w));
    double le = 0, ge = 0;
    for (int s = 0; s <= smax; ++s) {
      if (s <= wk) le += count[s];
      if (s >= wk) ge += count[s];
    }
    r.p_value = std::min(1.0, 2.0 * std::min(le, ge) / total);
    r.exact = true;
    return r;
  }
  const double mu = n * (n + 1) / 4;
  const double var = n * (n + 1) * (2 * n + 1) / 24 - ties / 48;
  r.p_value = two_sided_normal(w - mu, std::sqrt(std::max(var, 0.0)));
  return r;
}

}  // namespace auvtune::stats
