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

TEST(Summarize, FailuresExcludedAndCounted) {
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
  EXPECT_DOUBLE_EQ(rows[0].center_error.median, 2.0);  // trials 0 and 2: errors 1 and 3
  EXPECT_DOUBLE_EQ(rows[0].mean_iterations, 1.0);
  EXPECT_EQ(rows[1].trials, 2);
  EXPECT_EQ(rows[1].failures, 1);
  EXPECT_EQ(rows[1].center_error.count, 1);
  EXPECT_DOUBLE_EQ(rows[1].radius_error.mean, -1.0);
  EXPECT_DOUBLE_EQ(rows[0].kcr_ratio[2].mean, 0.5);  // trials 0 and 2: ratios 0 and 1
  EXPECT_DOUBLE_EQ(rows[1].kcr_ratio[2].mean, 0.5);  // trial 1 only (trial 3 failed)
  EXPECT_EQ(rows[0].kcr_ratio[0].count, 0);          // never set: NaN, not counted
}

}  // namespace
}  // namespace arcid::exp
