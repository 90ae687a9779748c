#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "arcid/core/lines.hpp"
#include "eigen_assert.hpp"

namespace arcid {
namespace {

using std::numbers::pi;

TEST(CommonNormal, SkewLines) {
  // x axis and the line through (0, 0, 2) along y: distance 2, angle 90°.
  const CommonNormal cn = common_normal(Axis3{{5, 0, 0}, {1, 0, 0}}, Axis3{{0, 7, 2}, {0, 1, 0}});
  EXPECT_EQ(cn.kind, LinePairKind::skew);
  EXPECT_NEAR(cn.distance, 2.0, 1e-15);
  EXPECT_NEAR(cn.angle, pi / 2, 1e-15);
  ARCID_EXPECT_NEAR(cn.foot_first, Eigen::Vector3d(0, 0, 0), 1e-15);
  ARCID_EXPECT_NEAR(cn.foot_second, Eigen::Vector3d(0, 0, 2), 1e-15);
}

TEST(CommonNormal, ParallelIntersectingCoincident) {
  EXPECT_EQ(common_normal(Axis3{{0, 0, 0}, {0, 0, 1}}, Axis3{{1, 0, 5}, {0, 0, -1}}).kind,
            LinePairKind::parallel);
  EXPECT_EQ(common_normal(Axis3{{0, 0, 0}, {0, 0, 1}}, Axis3{{1, 0, 1}, {1, 0, 0}}).kind,
            LinePairKind::intersecting);
  EXPECT_EQ(common_normal(Axis3{{0, 0, 0}, {0, 0, 1}}, Axis3{{0, 0, 3}, {0, 0, 2}}).kind,
            LinePairKind::coincident);
}

TEST(DhFromLines, RecoversAKnownRow) {
  // Frame 0 = world. Axis 1 obtained by the D-H row (θ=0.4, d=1.5, a=2, α=0.7) from z0.
  const double th = 0.4, d = 1.5, a = 2.0, al = 0.7;
  const Eigen::Vector3d x1(std::cos(th), std::sin(th), 0);
  const Eigen::Vector3d origin1 = Eigen::Vector3d(0, 0, d) + a * x1;
  const Eigen::Vector3d y1(-std::sin(th), std::cos(th), 0);
  const Eigen::Vector3d z1 = std::cos(al) * Eigen::Vector3d::UnitZ() + std::sin(al) * -y1;
  // Rx(α) maps z to (0, −sin α, cos α) in the rotated frame: z1 = cos α·z0 − sin α·y1.
  const DhStep step = dh_from_lines(DhFrame{}, Axis3{origin1 + 3.0 * z1, z1});
  EXPECT_EQ(step.kind, LinePairKind::skew);
  EXPECT_NEAR(step.parameters.theta, th, 1e-14);
  EXPECT_NEAR(step.parameters.d, d, 1e-14);
  EXPECT_NEAR(step.parameters.a, a, 1e-14);
  EXPECT_NEAR(step.parameters.alpha, al, 1e-14);
  ARCID_EXPECT_NEAR(step.next.origin, origin1, 1e-14);
}

TEST(AngleBetweenLines, IsModuloTheDirectionsSign) {
  // Lines, not vectors: u and −u are the same line; 120° between directions is 60° between lines.
  const Eigen::Vector3d u(1, 2, -2), v = Eigen::Vector3d(3, -1, 0.5).normalized();
  EXPECT_NEAR(angle_between_lines(u, -u), 0.0, 1e-15);
  const Eigen::Vector3d w = std::cos(2 * std::numbers::pi / 3) * Eigen::Vector3d::UnitX() +
                            std::sin(2 * std::numbers::pi / 3) * Eigen::Vector3d::UnitY();
  EXPECT_NEAR(angle_between_lines(Eigen::Vector3d::UnitX(), w), std::numbers::pi / 3, 1e-15);
  EXPECT_NEAR(angle_between_lines(u, v), angle_between_lines(-u, v), 1e-15);
  EXPECT_LE(angle_between_lines(u, v), std::numbers::pi / 2);
}

}  // namespace
}  // namespace arcid
