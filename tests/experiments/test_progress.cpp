// The progress line: the time-left estimate from the completion rate and the bar's width.
#include <gtest/gtest.h>

#include <cmath>

#include "arcid/experiments/progress.hpp"

namespace arcid::exp {
namespace {

TEST(EtaEstimator, ConstantRateGivesTheExactTimeLeft) {
  EtaEstimator eta(100, 0);
  EXPECT_TRUE(std::isnan(eta.seconds_left()));           // nothing completed yet
  for (int k = 1; k <= 40; ++k) eta.update(0.5 * k, k);  // 2 units per second
  EXPECT_DOUBLE_EQ(eta.fraction(), 0.4);
  EXPECT_NEAR(eta.seconds_left(), 30.0, 1e-9);
}

// Units of the second half cost 2.7 times those of the first, as in a study whose later
// scenarios have more points. 40 s into the slow half the smoothed rate (time constant 20 s)
// puts the time left within 30 % of the truth (18 % here), while the cumulative average, the
// old estimate, is 48 % short.
TEST(EtaEstimator, FollowsAChangeOfUnitCost) {
  EtaEstimator eta(200, 0);
  double t = 0.0;
  int done = 0;
  for (; done < 100;) eta.update(t += 0.5, ++done);            // 2 units/s for 50 s
  for (int k = 0; k < 30; ++k) eta.update(t += 1.35, ++done);  // then 1/1.35 units/s
  const double truth = (200 - done) * 1.35;
  const double cumulative = (200 - done) * t / done;
  EXPECT_LT(std::abs(eta.seconds_left() - truth), 0.3 * truth);
  EXPECT_GT(std::abs(cumulative - truth), 0.4 * truth);
}

TEST(EtaEstimator, ResumedUnitsCountAsDoneButNotTowardsTheRate) {
  EtaEstimator eta(100, 60);
  EXPECT_DOUBLE_EQ(eta.fraction(), 0.6);
  EXPECT_TRUE(std::isnan(eta.seconds_left()));
  eta.update(2.0, 64);  // 4 units in 2 s
  EXPECT_NEAR(eta.seconds_left(), 36 / 2.0, 1e-12);
}

TEST(EtaEstimator, AStallMakesTheEstimateGrow) {
  EtaEstimator eta(10, 0);
  eta.update(1.0, 1);
  EXPECT_NEAR(eta.seconds_left(), 9.0, 1e-12);
  eta.update(11.0, 1);  // ten seconds without a completion: at most 0.1 units/s
  EXPECT_NEAR(eta.seconds_left(), 90.0, 1e-9);
  eta.update(11.0, 10);
  EXPECT_EQ(eta.seconds_left(), 0.0);
}

TEST(ProgressLine, FitsTheTerminalWidth) {
  for (const int columns : {20, 40, 60, 71, 72, 80, 200}) {
    const std::string line = progress_line("identification-experimental", 0.5, 65.0, columns);
    EXPECT_LT(static_cast<int>(line.size()), columns) << line;
    EXPECT_NE(line.find("50%"), std::string::npos) << line;
  }
  EXPECT_NE(progress_line("run", 0.25, 65.0, 80).find("ETA 1m05s"), std::string::npos);
  EXPECT_NE(progress_line("run", 0.25, 7300.0, 80).find("ETA 2h01m"), std::string::npos);
  EXPECT_NE(progress_line("run", 0.0, std::nan(""), 80).find("ETA --"), std::string::npos);
  // The bar grows with the room it has.
  EXPECT_GT(progress_line("run", 0.5, 1.0, 120).size(), progress_line("run", 0.5, 1.0, 50).size());
}

}  // namespace
}  // namespace arcid::exp
