// Exercise trajectories: velocities are the time derivatives of the lengths, forces balance the
// ankle torques, and sweeps outside the ranges or too fast are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "arcid/core/units.hpp"
#include "arcid/kinematics/robot/jacobian.hpp"
#include "arcid/kinematics/robot/trajectory.hpp"
#include "eigen_assert.hpp"

namespace arcid {
namespace {

TEST(RobotTrajectory, VelocitiesAreDerivativesOfTheLengths) {
  const RobotGeometry g = seed_robot_geometry();
  Exercise e;
  e.sample_rate = 10000.0;  // dt = 1e-4 s: central differences err by O(dt²·L''') ~ 1e-8 m/s
  e.duration = 1.0;
  const RobotTrajectory t = robot_trajectory(g, e);
  ASSERT_TRUE(t.ok()) << t.message;
  ASSERT_EQ(t.samples.size(), 10001u);
  double worst = 0.0;
  for (std::size_t k = 1; k + 1 < t.samples.size(); k += 97) {
    const Eigen::Vector2d fd =
        (t.samples[k + 1].leg_lengths - t.samples[k - 1].leg_lengths) / (2.0 / e.sample_rate);
    worst = std::max(worst, (fd - t.samples[k].leg_velocities).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(RobotTrajectory, ForcesBalanceTheAnkleTorquesAndTheDefaultCrossesTheSingularCurve) {
  const RobotGeometry g = seed_robot_geometry();
  const Exercise e;
  const RobotTrajectory t = robot_trajectory(g, e);
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t.samples.size(), 401u);
  EXPECT_LE(t.peak_angular_velocity, 10.0);
  // The full θ_dp range passes det J_q = 0 (near θ_dp ≈ 9°): the forces there are large.
  EXPECT_TRUE(t.crosses_singular_curve);
  EXPECT_GT(t.peak_actuator_force, 1e4);
  for (const TrajectorySample& s : t.samples) {
    const RobotState st = robot_state(g, s.angles_deg * kRadiansPerDegree);
    const Eigen::Vector2d q = st.constrained_jacobian.transpose() * s.actuator_forces;
    // Relative to the forces: J_q is ill conditioned near the curve.
    EXPECT_NEAR(q(0), e.ankle_torques(0), 1e-9 * (1 + s.actuator_forces.norm()));
    EXPECT_NEAR(q(1), e.ankle_torques(1), 1e-9 * (1 + s.actuator_forces.norm()));
  }
  // A sweep that stays on one side of the curve does not cross it.
  Exercise plantar = e;
  plantar.dp = SineSweep{-25.0, 15.0, 0.25, 0.0};
  EXPECT_FALSE(robot_trajectory(g, plantar).crosses_singular_curve);
}

TEST(RobotTrajectory, RefusesSweepsOutsideTheRangesOrTooFast) {
  const RobotGeometry g = seed_robot_geometry();
  Exercise wide;
  wide.dp.amplitude_deg = 40.0;  // −45° .. 35°
  EXPECT_EQ(robot_trajectory(g, wide).status, TrajectoryStatus::outside_workspace);
  Exercise fast;
  fast.dp.frequency_hz = 3.0;  // 35° · 2π · 3 Hz = 11.5 rad/s
  const RobotTrajectory t = robot_trajectory(g, fast);
  EXPECT_EQ(t.status, TrajectoryStatus::too_fast);
  EXPECT_TRUE(t.samples.empty());
  Exercise bad;
  bad.duration = 0.0;
  EXPECT_EQ(robot_trajectory(g, bad).status, TrajectoryStatus::invalid_exercise);
  bad = Exercise{};
  bad.sample_rate = 1e12;
  EXPECT_EQ(robot_trajectory(g, bad).status, TrajectoryStatus::invalid_exercise);
  bad = Exercise{};
  bad.ie.center_deg = kNaN;
  EXPECT_EQ(robot_trajectory(g, bad).status, TrajectoryStatus::invalid_exercise);
}

}  // namespace
}  // namespace arcid
