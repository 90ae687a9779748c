#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "arcid/experiments/records.hpp"
#include "arcid/experiments/stats.hpp"

namespace arcid::exp {
namespace {

TEST(Stats, HandComputedSample) {
  const std::vector<double> v{4, 1, 3, 2, 10};
  const SampleStats s = describe(v);
  EXPECT_EQ(s.count, 5);
  EXPECT_DOUBLE_EQ(s.mean, 4.0);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  // Sample variance: (0 + 9 + 1 + 4 + 36)/4 = 12.5; se = √(12.5/5).
  EXPECT_DOUBLE_EQ(s.se_mean, std::sqrt(12.5 / 5.0));
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt((16 + 1 + 9 + 4 + 100) / 5.0));
  EXPECT_DOUBLE_EQ(s.p25, 2.0);
  EXPECT_DOUBLE_EQ(s.p75, 4.0);
  EXPECT_DOUBLE_EQ(s.p90, 4.0 + 0.6 * 6.0);  // h = 3.6 between 4 and 10
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 10.0);
}

TEST(Stats, EmptySampleIsNaN) {
  const SampleStats s = describe(std::vector<double>{});
  EXPECT_EQ(s.count, 0);
  EXPECT_TRUE(std::isnan(s.mean));
  EXPECT_TRUE(std::isnan(s.median));
}

TEST(Stats, MedianStandardErrorOfUniformGrid) {
  // 0..100: ranks 50 ± 5 → quantiles 45 and 55 → se = 5 (= √n/2 order statistics apart / 2).
  std::vector<double> v;
  for (int i = 0; i <= 100; ++i) v.push_back(i);
  const SampleStats s = describe(v);
  EXPECT_NEAR(s.se_median,
              0.5 * (quantile_sorted(v, 0.5 + 0.5 * std::sqrt(101.0) / 101.0) -
                     quantile_sorted(v, 0.5 - 0.5 * std::sqrt(101.0) / 101.0)),
              1e-12);
  EXPECT_NEAR(s.se_median, 4.975, 0.01);
}

TEST(Stats, ChiSquaredMedians) {
  EXPECT_NEAR(chi_squared_median(3), 2.366, 5e-4);  // docs/methods.md §4.4
  EXPECT_NEAR(chi_squared_median(2), 2.0 * std::log(2.0), 1e-6);
  EXPECT_NEAR(chi_squared_median(10), 9.342, 0.01);  // tables: 9.3418
}

TEST(Summarize, FailuresCountInAllTrialAndNotInConverged) {
  std::vector<TrialRecord> records;
  for (int t = 0; t < 4; ++t) {
    TrialRecord r;
    r.scenario = 0;
    r.method = t % 2;
    r.trial = t / 2;
    r.failed = (t == 3);
    r.iterations = t;
    r.center_error = t + 1.0;
    r.radius_error = t % 2 ? -1.0 : 1.0;
    r.q = 3.0;
    r.kcr_ratio[2] = 0.5 * t;
    records.push_back(r);
  }
  const auto rows = summarize(records, 1, 2, 0);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].trials, 2);
  EXPECT_EQ(rows[0].failures, 0);
  // No failure: both views agree (trials 0 and 2: errors 1 and 3).
  EXPECT_DOUBLE_EQ(rows[0].center_error.all.median, 2.0);
  EXPECT_DOUBLE_EQ(rows[0].center_error.converged.median, 2.0);
  EXPECT_DOUBLE_EQ(rows[0].radius_error.all.mean, 1.0);
  EXPECT_DOUBLE_EQ(rows[0].mean_iterations, 1.0);
  EXPECT_EQ(rows[1].trials, 2);
  EXPECT_EQ(rows[1].failures, 1);
  EXPECT_EQ(rows[1].center_error.converged.count, 1);
  EXPECT_EQ(rows[1].center_error.all.count, 2);
  // Trial 1 (error 2) and the failed trial 3 (+inf): the median interpolates into the failure.
  EXPECT_TRUE(std::isinf(rows[1].center_error.all.median));
  EXPECT_DOUBLE_EQ(rows[1].center_error.converged.median, 2.0);
  EXPECT_TRUE(std::isinf(rows[1].center_error.all.mean));
  // A signed error has no value for a failed trial: undefined over all trials.
  EXPECT_TRUE(std::isnan(rows[1].radius_error.all.mean));
  EXPECT_DOUBLE_EQ(rows[1].radius_error.converged.mean, -1.0);
  EXPECT_DOUBLE_EQ(rows[0].kcr_ratio[2].converged.mean, 0.5);  // trials 0 and 2: ratios 0 and 1
  EXPECT_DOUBLE_EQ(rows[1].kcr_ratio[2].converged.mean, 0.5);  // trial 1 only (trial 3 failed)
  EXPECT_EQ(rows[0].kcr_ratio[0].converged.count, 0);          // never set: NaN, not counted
}

// The failure-counting rule the studies rely on: a failure is an error larger than any measured
// one, so the median stays finite while fewer than half the trials failed and becomes +inf
// ("undefined: half or more failed") once half or more did.
TEST(Stats, MedianWithFailuresCountedAsInfinite) {
  const std::vector<double> ok{1, 2, 3, 4, 5, 6};
  // 6 finite + 2 failures = 8 values: the median (ranks 4 and 5 of 8) is (4 + 5)/2 = 4.5, larger
  // than the converged median 3.5 — the failures push it up, as they must.
  const SampleStats two = describe_with_failures(ok, 2);
  EXPECT_EQ(two.count, 8);
  EXPECT_DOUBLE_EQ(two.median, 4.5);
  EXPECT_DOUBLE_EQ(describe(ok).median, 3.5);
  EXPECT_TRUE(std::isinf(two.mean));
  EXPECT_TRUE(std::isinf(two.rms));
  EXPECT_TRUE(std::isinf(two.p90));  // the top 2 of 8 are failures
  EXPECT_DOUBLE_EQ(two.p25, 2.75);   // h = 1.75 between 2 and 3
  EXPECT_DOUBLE_EQ(two.min, 1.0);
  // 5 finite + 5 failures: the median interpolates between 5 and +inf, undefined.
  EXPECT_TRUE(std::isinf(describe_with_failures(std::vector<double>{1, 2, 3, 4, 5}, 5).median));
  // 5 finite + 4 failures (4 < 9/2): the median is the 5th value, finite.
  EXPECT_DOUBLE_EQ(describe_with_failures(std::vector<double>{1, 2, 3, 4, 5}, 4).median, 5.0);
  // Every trial failed: +inf, never NaN.
  const SampleStats none = describe_with_failures(std::vector<double>{}, 5);
  EXPECT_EQ(none.count, 5);
  EXPECT_TRUE(std::isinf(none.median));
  EXPECT_TRUE(std::isinf(none.p10));
  EXPECT_TRUE(std::isinf(none.se_median));
}

TEST(Stats, MedianStandardErrorIsInfiniteWhenItsIntervalReachesTheFailures) {
  // 60 finite + 38 failures = 98: the median (0-based position 48.5) and the upper bracket
  // (0.5 + √98/2/98)·97 ≈ 53.4 are inside the 60 finite values.
  std::vector<double> ok;
  for (int i = 1; i <= 60; ++i) ok.push_back(i);
  const SampleStats inside = describe_with_failures(ok, 38);
  EXPECT_TRUE(std::isfinite(inside.median));
  EXPECT_TRUE(std::isfinite(inside.se_median));
  // 60 + 56 = 116: the median (57.5) is finite, the bracket (0.5 + √116/2/116)·115 ≈ 62.8 is not.
  const SampleStats reach = describe_with_failures(ok, 56);
  EXPECT_TRUE(std::isfinite(reach.median));
  EXPECT_TRUE(std::isinf(reach.se_median));
}

TEST(Stats, FailureRateStandardError) {
  EXPECT_NEAR(failure_rate_se(50, 100), std::sqrt(50.5 / 101 * (50.5 / 101) / 100), 1e-15);
  EXPECT_GT(failure_rate_se(0, 100), 0.0);  // "0 of 100" is not an exact zero
  EXPECT_LT(failure_rate_se(0, 100), 0.01);
  EXPECT_TRUE(std::isnan(failure_rate_se(0, 0)));
}

}  // namespace
}  // namespace arcid::exp
