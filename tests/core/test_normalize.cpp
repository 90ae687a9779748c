#include <gtest/gtest.h>

#include "arcid/core/normalize.hpp"
#include "arcid/core/types.hpp"
#include "eigen_assert.hpp"

namespace arcid {
namespace {

TEST(Normalization, CentroidAndRmsRadius) {
  Eigen::Matrix2Xd p(2, 4);
  p << 1, 3, 3, 1,  //
      1, 1, 3, 3;
  const auto n = compute_normalization<2>(p);
  ARCID_EXPECT_NEAR(n.centroid, Eigen::Vector2d(2, 2), 1e-15);
  EXPECT_NEAR(n.scale, std::sqrt(2.0), 1e-15);
  const Eigen::Matrix2Xd q = n.apply(p);
  EXPECT_NEAR(q.squaredNorm() / 4.0, 1.0, 1e-15);
  ARCID_EXPECT_NEAR(n.unapply(q.col(2)), p.col(2), 1e-15);
}

TEST(Normalization, SurvivesHugeOffsets) {
  // Spread 1 at offset 1e7: a one-pass raw second moment would lose ~14 digits; the shifted sums
  // keep the scale to ~1e-9 (the rounding of the coordinates themselves is 2e-9).
  Eigen::Matrix2Xd p(2, 4);
  p << 1, -1, 0, 0,  //
      0, 0, 1, -1;
  p.array() += 1e7;
  const auto n = compute_normalization<2>(p);
  EXPECT_NEAR(n.scale, 1.0, 1e-8);
  EXPECT_FALSE(points_coincide(n.scale, 1e7));
}

// Spreads whose squares overflow (1e300) or leave the normal range (1e-300): the same centroid
// and scale as the unit-size data, scaled (adversarial corpus: magnitude_1e±300 were reported as
// coincident).
TEST(Normalization, SpreadsBeyondTheRangeOfSquares) {
  Eigen::Matrix2Xd p(2, 4);
  p << 1, 3, 3, 1,  //
      1, 1, 3, 3;
  for (const double m : {1e300, 1e-300, 1e160, 1e-160}) {
    SCOPED_TRACE(m);
    const auto n = compute_normalization<2>(Eigen::Matrix2Xd(m * p));
    EXPECT_NEAR(n.scale / m, std::sqrt(2.0), 1e-15);
    ARCID_EXPECT_NEAR(n.centroid / m, Eigen::Vector2d(2, 2), 1e-15);
    EXPECT_FALSE(points_coincide(n.scale, 3 * m));
  }
}

TEST(Normalization, CoincidentPointsAreDetected) {
  Eigen::Matrix2Xd p = Eigen::Matrix2Xd::Constant(2, 5, 3.25);
  const auto n = compute_normalization<2>(p);
  EXPECT_TRUE(points_coincide(n.scale, 3.25));
  EXPECT_TRUE(points_coincide(0.0, 0.0));
}

TEST(Plane, CanonicalSign) {
  const Plane3 a = canonical_plane(Eigen::Vector3d(0, 0, -2), -4);
  ARCID_EXPECT_NEAR(a.normal, Eigen::Vector3d(0, 0, 1), 0.0);
  EXPECT_EQ(a.offset, 2.0);
  const Plane3 b = canonical_plane(Eigen::Vector3d(0, -1, 0.5), 0);
  EXPECT_GT(b.normal.y(), 0.0);
  EXPECT_NEAR(b.normal.norm(), 1.0, 1e-15);
}

}  // namespace
}  // namespace arcid
