// Exercise trajectories: velocities are the time derivatives of the lengths, forces balance the
// ankle torques, and sweeps outside the ranges or too fast are refused.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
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


TEST(RobotTrajectory, AngularVelocityIsTheDerivativeOfThePlatformRotationAtEverySample) {
  // ω from R(t): R(t+dt)·R(t−dt)ᵀ = exp([ω]× 2dt) + O(dt³), so the rotation angle of that
  // product over 2dt errs by O(dt²·ω̈) ~ 1e-6 rad/s at dt = 1 ms. Both joints move, and the
  // phases make every combination of their rates occur.
  const RobotGeometry g = seed_robot_geometry();
  Exercise e;
  e.dp.phase_rad = 0.7;
  e.sample_rate = 1000.0;
  e.duration = 4.0;
  const RobotTrajectory t = robot_trajectory(g, e);
  ASSERT_TRUE(t.ok()) << t.message;
  const auto rotation = [&](const TrajectorySample& s) -> Eigen::Matrix3d {
    return base_T_platform(g, s.angles_deg * kRadiansPerDegree).linear();
  };
  double worst = 0.0, peak = 0.0;
  for (std::size_t k = 1; k + 1 < t.samples.size(); ++k) {
    const Eigen::AngleAxisd step(rotation(t.samples[k + 1]) *
                                 rotation(t.samples[k - 1]).transpose());
    const double omega = step.angle() / (2.0 / e.sample_rate);
    worst = std::max(worst, std::abs(omega - t.samples[k].angular_velocity));
    peak = std::max(peak, t.samples[k].angular_velocity);
  }
  EXPECT_LT(worst, 1e-5);
  EXPECT_GT(peak, 1.0);  // the comparison is not of small numbers
  EXPECT_LE(peak, t.peak_angular_velocity);
}

// One joint swept from its rate's peak at t = 0 (θ̇ = A·2πf·cos(2πf t)), the other held still.
Exercise single_joint(bool dp, double amplitude_deg, double frequency_hz) {
  Exercise e;
  e.duration = 1.0;
  e.dp = SineSweep{-5.0, dp ? amplitude_deg : 0.0, dp ? frequency_hz : 0.0, 0.0};
  e.ie = SineSweep{0.0, dp ? 0.0 : amplitude_deg, dp ? 0.0 : frequency_hz, 0.0};
  return e;
}

TEST(RobotTrajectory, TooFastForEachJointAloneAndForTheirCombination) {
  // One joint alone: ‖ω‖ = |θ̇| (each passive twist has a unit angular part), peak A·2πf at t = 0.
  const RobotGeometry g = seed_robot_geometry();
  for (const bool dp : {true, false}) {
    const double amplitude = dp ? 30.0 : 20.0;
    const double rate_per_hz = amplitude * kRadiansPerDegree * 2 * std::numbers::pi;
    const double f_ok = 9.5 / rate_per_hz, f_fast = 10.5 / rate_per_hz;
    const RobotTrajectory slow = robot_trajectory(g, single_joint(dp, amplitude, f_ok));
    ASSERT_TRUE(slow.ok()) << (dp ? "dp " : "ie ") << slow.message;
    EXPECT_NEAR(slow.peak_angular_velocity, 9.5, 1e-12 * 9.5);
    EXPECT_EQ(robot_trajectory(g, single_joint(dp, amplitude, f_fast)).status,
              TrajectoryStatus::too_fast)
        << (dp ? "dp" : "ie");
  }
  // Both joints at a 7 rad/s peak rate each, peaks together at t = 0: ‖ω‖ = ‖7·u_UAJ + 7·u_STJ‖
  // with the axes ~60° apart is ≈ 12 rad/s > 10, although each joint alone is within the bound.
  Exercise both;
  both.duration = 1.0;
  both.dp = SineSweep{-5.0, 30.0, 7.0 / (30.0 * kRadiansPerDegree * 2 * std::numbers::pi), 0.0};
  both.ie = SineSweep{0.0, 20.0, 7.0 / (20.0 * kRadiansPerDegree * 2 * std::numbers::pi), 0.0};
  const RobotState at_start = robot_state(g, Eigen::Vector2d(-5.0 * kRadiansPerDegree, 0.0));
  const double combined =
      (at_start.passive_twists.bottomRows<3>() * Eigen::Vector2d(7.0, 7.0)).norm();
  ASSERT_GT(combined, 10.5);
  EXPECT_EQ(robot_trajectory(g, both).status, TrajectoryStatus::too_fast);
  DesignRequirements looser;
  looser.angular_velocity = 2.0 * combined;
  const RobotTrajectory t = robot_trajectory(g, both, RobotWorkspace{}, looser);
  ASSERT_TRUE(t.ok()) << t.message;
  EXPECT_NEAR(t.samples[0].angular_velocity, combined, 1e-12 * combined);
}

TEST(RobotTrajectory, PeaksAreThoseOfTheSamplesAndOfTheFiniteDifferences) {
  const RobotGeometry g = seed_robot_geometry();
  Exercise e;
  e.dp = SineSweep{-25.0, 15.0, 0.5, 0.3};  // stays off the singular curve: finite forces
  e.sample_rate = 2000.0;
  e.duration = 2.0;
  const RobotTrajectory t = robot_trajectory(g, e);
  ASSERT_TRUE(t.ok()) << t.message;
  ASSERT_FALSE(t.crosses_singular_curve);
  double leg_speed = 0.0, fd_speed = 0.0, force = 0.0;
  for (std::size_t k = 0; k < t.samples.size(); ++k) {
    leg_speed = std::max(leg_speed, t.samples[k].leg_velocities.cwiseAbs().maxCoeff());
    force = std::max(force, t.samples[k].actuator_forces.cwiseAbs().maxCoeff());
    if (k == 0 || k + 1 == t.samples.size()) continue;
    const Eigen::Vector2d fd =
        (t.samples[k + 1].leg_lengths - t.samples[k - 1].leg_lengths) * (e.sample_rate / 2.0);
    fd_speed = std::max(fd_speed, fd.cwiseAbs().maxCoeff());
  }
  EXPECT_EQ(t.peak_leg_speed, leg_speed);
  EXPECT_EQ(t.peak_actuator_force, force);
  // Central differences at dt = 0.5 ms: O(dt²·L''') ~ 1e-8 m/s; the end samples are left out.
  EXPECT_NEAR(t.peak_leg_speed, fd_speed, 1e-5 * fd_speed);
  EXPECT_GT(t.peak_leg_speed, 0.01);
}

}  // namespace
}  // namespace arcid
