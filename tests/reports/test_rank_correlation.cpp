// Spearman's ρ with ties: mid-ranks and the Pearson correlation of the ranks, checked against
// values worked by hand (the untied formula 1 − 6Σd²/(n(n²−1)) gives a different number).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "rank_correlation.hpp"

namespace arcid::reports {
namespace {

TEST(RankCorrelation, MidRanksShareTiedPlaces) {
  const std::vector<double> v{3.0, 1.0, 3.0, 2.0, 3.0};
  EXPECT_EQ(mid_ranks(v), (std::vector<double>{4.0, 1.0, 4.0, 2.0, 4.0}));
  EXPECT_EQ(mid_ranks(std::vector<double>{5.0, 5.0}), (std::vector<double>{1.5, 1.5}));
}

TEST(RankCorrelation, PerfectAndReversedOrders) {
  const std::vector<double> x{1, 2, 3, 4, 5}, y{10, 20, 25, 40, 100}, z{9, 7, 5, 3, 1};
  EXPECT_DOUBLE_EQ(spearman_rho(x, y), 1.0);
  EXPECT_DOUBLE_EQ(spearman_rho(x, z), -1.0);
}

TEST(RankCorrelation, TiesByHand) {
  // x = (1, 2, 3, 4), y = (1, 1, 2, 3): ranks of y (1.5, 1.5, 3, 4). Centred ranks (mean 2.5):
  // x −1.5 −0.5 0.5 1.5, y −1 −1 0.5 1.5. Σxy = 1.5 + 0.5 + 0.25 + 2.25 = 4.5,
  // Σx² = 5, Σy² = 1 + 1 + 0.25 + 2.25 = 4.5: ρ = 4.5/√22.5 = 0.9487; the untied formula
  // (Σd² = 0.25 + 0.25 + 0 + 0 = 0.5) would give 1 − 3/60 = 0.95.
  const std::vector<double> x{1, 2, 3, 4}, y{1, 1, 2, 3};
  EXPECT_NEAR(spearman_rho(x, y), 4.5 / std::sqrt(22.5), 1e-15);
  // Ties in both: the tied pair of x against a tied pair of y in the same places is perfect.
  EXPECT_DOUBLE_EQ(spearman_rho(std::vector<double>{1, 1, 2}, std::vector<double>{5, 5, 9}), 1.0);
}

TEST(RankCorrelation, UndefinedCasesAreNaN) {
  EXPECT_TRUE(std::isnan(spearman_rho(std::vector<double>{1}, std::vector<double>{2})));
  EXPECT_TRUE(std::isnan(spearman_rho(std::vector<double>{1, 2}, std::vector<double>{1})));
  EXPECT_TRUE(
      std::isnan(spearman_rho(std::vector<double>{1, 1, 1}, std::vector<double>{1, 2, 3})));
}

}  // namespace
}  // namespace arcid::reports
