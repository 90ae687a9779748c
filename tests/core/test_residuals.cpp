#include <gtest/gtest.h>

#include "arcid/core/residuals.hpp"

namespace arcid {
namespace {

TEST(Residuals, CircleSignedDistances) {
  Eigen::Matrix2Xd p(2, 3);
  p << 2, 0, 0,  //
      0, 0.5, 0;
  const Eigen::VectorXd r = circle_residuals(p, Circle2{{0, 0}, 1.0});
  EXPECT_DOUBLE_EQ(r[0], 1.0);
  EXPECT_DOUBLE_EQ(r[1], -0.5);
  EXPECT_DOUBLE_EQ(r[2], -1.0);
  EXPECT_DOUBLE_EQ(rms(r), std::sqrt((1.0 + 0.25 + 1.0) / 3.0));
}

TEST(Residuals, PlaneCircle3AndAxis) {
  Eigen::Matrix3Xd p(3, 2);
  p << 3, 0,  //
      0, 0,   //
      4, 0;
  EXPECT_DOUBLE_EQ(plane_residuals(p, Plane3{{0, 0, 1}, 1.0})[0], 3.0);
  const Circle3 c{{0, 0, 0}, {0, 0, 1}, 2.0};
  const Eigen::VectorXd d = circle3_distances(p, c);
  EXPECT_DOUBLE_EQ(d[0], std::hypot(4.0, 1.0));
  EXPECT_DOUBLE_EQ(d[1], 2.0);  // the centre is R from every point of the circle
  EXPECT_DOUBLE_EQ(axis_distances(p, Axis3{{0, 0, 0}, {0, 0, 2}})[0], 3.0);
}

TEST(Residuals, RmsOfNothingIsNaN) { EXPECT_TRUE(std::isnan(rms(Eigen::VectorXd()))); }

}  // namespace
}  // namespace arcid
