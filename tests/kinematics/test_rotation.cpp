#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <boost/random/mersenne_twister.hpp>
#include <boost/random/uniform_real_distribution.hpp>
#include <numbers>

#include "arcid/kinematics/rotation.hpp"
#include "arcs.hpp"
#include "eigen_assert.hpp"

namespace arcid {
namespace {

using std::numbers::pi;

// A handful of trigonometric evaluations: ulp-level errors times a small factor.
constexpr double kTight = 1e-13;

TEST(RollPitchYaw, SingleAxisRotations) {
  ARCID_EXPECT_NEAR(rotation_from_rpy({0.3, 0, 0}),
                    Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix(), kTight);
  ARCID_EXPECT_NEAR(rotation_from_rpy({0, 0.3, 0}),
                    Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix(), kTight);
  ARCID_EXPECT_NEAR(rotation_from_rpy({0, 0, 0.3}),
                    Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix(), kTight);
}

TEST(RollPitchYaw, OrderIsZThenYThenX) {
  // R = Rz(γ)·Ry(β)·Rx(α): the x axis of the rotated frame is Rz(γ)Ry(β)·e_x, independent of α.
  const RollPitchYaw rpy{0.4, -0.5, 1.2};
  const Eigen::Matrix3d R = rotation_from_rpy(rpy);
  const Eigen::Vector3d x(std::cos(rpy.yaw) * std::cos(rpy.pitch),
                          std::sin(rpy.yaw) * std::cos(rpy.pitch), -std::sin(rpy.pitch));
  ARCID_EXPECT_NEAR(R.col(0), x, kTight);
}

TEST(RollPitchYaw, RoundTripOverRandomAngles) {
  boost::random::mt19937_64 rng(test::seed_for("RollPitchYaw.RoundTrip"));
  boost::random::uniform_real_distribution<double> full(-pi, pi),
      half(-pi / 2 + 1e-3, pi / 2 - 1e-3);
  for (int i = 0; i < 1000; ++i) {
    const RollPitchYaw rpy{full(rng), half(rng), full(rng)};
    const RollPitchYaw back = roll_pitch_yaw(rotation_from_rpy(rpy));
    // cos β ≥ 1e-3 here: roll and yaw lose at most a factor 1/cos β of accuracy.
    EXPECT_NEAR(back.roll, rpy.roll, 1e-10);
    EXPECT_NEAR(back.pitch, rpy.pitch, 1e-12);
    EXPECT_NEAR(back.yaw, rpy.yaw, 1e-10);
  }
}

TEST(RollPitchYaw, GimbalLockStillRebuildsTheRotation) {
  for (double pitch : {pi / 2, -pi / 2}) {
    const Eigen::Matrix3d R = rotation_from_rpy({0.7, pitch, -0.2});
    const RollPitchYaw rpy = roll_pitch_yaw(R);
    EXPECT_EQ(rpy.roll, 0.0);
    EXPECT_NEAR(rpy.pitch, pitch, 1e-8);  // atan2(1, ~1e-17): exact to rounding of R
    ARCID_EXPECT_NEAR(rotation_from_rpy(rpy), R, 1e-8);
  }
}

}  // namespace
}  // namespace arcid
