#include "arcid/experiments/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace arcid::exp {

double quantile_sorted(std::span<const double> sorted, double p) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double h = p * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double w = h - static_cast<double>(lo);
  // Failed trials are +inf: inf − inf or 0·inf must not turn a quantile into NaN.
  if (std::isinf(sorted[lo])) return sorted[lo];
  if (std::isinf(sorted[hi])) return w > 0.0 ? sorted[hi] : sorted[lo];
  return sorted[lo] + w * (sorted[hi] - sorted[lo]);
}

SampleStats describe(std::span<const double> values) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  SampleStats s{0, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan};
  const auto n = values.size();
  s.count = static_cast<int>(n);
  if (n == 0) return s;
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  double sum = 0.0, sum_sq = 0.0;
  for (const double v : sorted) {
    sum += v;
    sum_sq += v * v;
  }
  const double dn = static_cast<double>(n);
  s.mean = sum / dn;
  if (std::isinf(s.mean)) {
    s.se_mean = s.mean;  // an infinite mean has no finite uncertainty
  } else {
    double dev_sq = 0.0;  // second pass: no cancellation in the variance
    for (const double v : sorted) dev_sq += (v - s.mean) * (v - s.mean);
    s.se_mean = n > 1 ? std::sqrt(dev_sq / (dn - 1.0) / dn) : nan;
  }
  s.rms = std::sqrt(sum_sq / dn);
  s.median = quantile_sorted(sorted, 0.5);
  // The ranks n/2 ± √n/2 bracket the median with ≈68 % coverage for any continuous
  // distribution (binomial order-statistic interval), so half their distance estimates one
  // standard error without assuming normality — the errors here are heavy-tailed.
  if (n >= 4) {
    const double half_width = 0.5 * std::sqrt(dn);
    const double lo = std::max(0.0, 0.5 * dn - half_width) / dn;
    const double hi = std::min(dn, 0.5 * dn + half_width) / dn;
    const double upper = quantile_sorted(sorted, hi);
    s.se_median = std::isinf(upper) ? upper : 0.5 * (upper - quantile_sorted(sorted, lo));
  }
  s.p10 = quantile_sorted(sorted, 0.10);
  s.p25 = quantile_sorted(sorted, 0.25);
  s.p75 = quantile_sorted(sorted, 0.75);
  s.p90 = quantile_sorted(sorted, 0.90);
  s.min = sorted.front();
  s.max = sorted.back();
  return s;
}

SampleStats describe_with_failures(std::span<const double> finite, int failures) {
  std::vector<double> all(finite.begin(), finite.end());
  all.insert(all.end(), static_cast<std::size_t>(std::max(0, failures)),
             std::numeric_limits<double>::infinity());
  return describe(all);
}

double failure_rate_se(int failures, int trials) {
  if (trials <= 0) return std::numeric_limits<double>::quiet_NaN();
  const double p = (failures + 0.5) / (trials + 1.0);
  return std::sqrt(p * (1.0 - p) / trials);
}

double chi_squared_median(int dof) {
  // Wilson–Hilferty approximation k(1 − 2/(9k))³, accurate to < 0.2 % for k ≥ 2; the exact
  // values used by the reports (k = 3: 2.36597, k = 6: 5.34812) are tabulated.
  switch (dof) {
    case 1:
      return 0.454936;
    case 2:
      return 1.386294;
    case 3:
      return 2.365974;
    case 6:
      return 5.348121;
    default: {
      const double k = dof;
      return k * std::pow(1.0 - 2.0 / (9.0 * k), 3);
    }
  }
}

}  // namespace arcid::exp
