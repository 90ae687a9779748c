// The design check over the workspace: reproduces the seed's seed-mode numbers, is deterministic,
// and its singularity report is consistent with det J_q.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "arcid/core/units.hpp"
#include "arcid/kinematics/robot/design.hpp"
#include "arcid/kinematics/robot/jacobian.hpp"

namespace arcid {
namespace {

TEST(RobotDesign, SeedModeReproducesTheSeedsForceAndSpeed) {
  const DesignCheck c = run_design_check(seed_robot_geometry());
  const SeedDesignValues seed;
  EXPECT_EQ(c.poses, 71 * 41 * 9);
  // docs/kinematics.md §3.3: max √λmax(C) = 0.2096 m (4 printed digits).
  EXPECT_NEAR(c.a_omega_max, 0.2096, 5e-5);
  // The seed prints 675 N and 2.1 m/s: agreement to half a unit of the last printed digit.
  EXPECT_NEAR(c.seed_min_actuator_force, seed.min_actuator_force, 0.5);
  EXPECT_NEAR(c.seed_min_actuator_speed, seed.min_actuator_speed, 0.05);
  // The bounds are the definitions applied to a_ω.
  EXPECT_DOUBLE_EQ(c.seed_min_actuator_speed, 10.0 * c.a_omega_max);
  EXPECT_DOUBLE_EQ(c.seed_min_actuator_force, 200.0 / c.a_omega_max / std::numbers::sqrt2);
  // The extreme lies on the boundary of the D box (docs/kinematics.md §3.4).
  const RobotGeometry g = seed_robot_geometry();
  EXPECT_TRUE(c.at_a_omega_max.d1 != g.d1_mean || c.at_a_omega_max.d2 != g.d2_mean);
  EXPECT_LT(c.a_omega_max_lowest, c.a_omega_max);
}

TEST(RobotDesign, IsDeterministicAndTwoDegreesAgreeWithOne) {
  const RobotGeometry g = seed_robot_geometry();
  const DesignCheck a = run_design_check(g);
  const DesignCheck b = run_design_check(g);
  EXPECT_EQ(a.leg_length.lo, b.leg_length.lo);
  EXPECT_EQ(a.leg_length.hi, b.leg_length.hi);
  EXPECT_EQ(a.a_omega_max, b.a_omega_max);
  EXPECT_EQ(a.speed_ratio_max, b.speed_ratio_max);
  EXPECT_EQ(a.min_singular_value, b.min_singular_value);
  DesignCheckOptions coarse;
  coarse.step_deg = 2.0;
  const DesignCheck c = run_design_check(g, coarse);
  EXPECT_EQ(c.poses, 36 * 21 * 9);
  // docs/kinematics.md §3.4: a 2° grid agrees with 1° to 1e-4 (the extremes sit on nodes of
  // both grids).
  EXPECT_NEAR(c.a_omega_max, a.a_omega_max, 1e-4);
  EXPECT_NEAR(c.leg_length.lo, a.leg_length.lo, 1e-4);
  EXPECT_NEAR(c.leg_length.hi, a.leg_length.hi, 1e-4);
}

TEST(RobotDesign, NoGridForABadStep) {
  for (double step : {0.0, -1.0, kNaN, 1e-9}) {
    DesignCheckOptions o;
    o.step_deg = step;
    const DesignCheck c = run_design_check(seed_robot_geometry(), o);
    EXPECT_EQ(c.poses, 0);
    EXPECT_TRUE(std::isnan(c.a_omega_max));
  }
}

TEST(RobotDesign, LegLengthExtremesAreThoseOfTheGrid) {
  const RobotGeometry g = seed_robot_geometry();
  const DesignCheck c = run_design_check(g);
  const auto lengths_at = [&](const DesignPose& p) {
    return leg_lengths(
        with_settings(g, p.d1, p.d2),
        Eigen::Vector2d(p.theta_dp_deg * kRadiansPerDegree, p.theta_ie_deg * kRadiansPerDegree));
  };
  EXPECT_EQ(lengths_at(c.at_shortest).minCoeff(), c.leg_length.lo);
  EXPECT_EQ(lengths_at(c.at_longest).maxCoeff(), c.leg_length.hi);
  // Short legs with the toes down, long ones with the toes up.
  EXPECT_EQ(c.at_shortest.theta_dp_deg, -40.0);
  EXPECT_EQ(c.at_longest.theta_dp_deg, 30.0);
}

TEST(RobotDesign, SingularCurveInsideTheWorkspace) {
  for (StjReading r : {StjReading::literal, StjReading::elevation, StjReading::projections}) {
    RobotGeometry g = seed_robot_geometry();
    g.stj_reading = r;
    const DesignCheck c = run_design_check(g);
    EXPECT_TRUE(c.singular_inside_workspace) << to_string(r);
    EXPECT_TRUE(std::isinf(c.constrained_min_actuator_force));
    EXPECT_GT(c.grid_max_actuator_force, c.neutral_actuator_force);
    ASSERT_EQ(c.settings.size(), 9u);
    for (const SettingSingularity& s : c.settings) {
      ASSERT_EQ(s.crossing_theta_dp_deg.size(), 1u);
      // The reported crossing is a root of det J_q (bisected to ~1e-14°; det' ~ 1e-2 m²/rad).
      const double dp = s.crossing_theta_dp_deg[0];
      const RobotGeometry gs = with_settings(g, s.d1, s.d2);
      EXPECT_LT(std::abs(robot_state(gs, Eigen::Vector2d(dp * kRadiansPerDegree, 0))
                             .constrained_jacobian.determinant()),
                1e-12);
      EXPECT_GT(dp, 0.0);
      EXPECT_LT(dp, 30.0);
    }
    // The closest approach on the grid is far below the neutral σ_min (~1e-2 m).
    EXPECT_LT(c.min_singular_value, 1e-3);
  }
}

TEST(RobotDesign, ConstrainedSpeedOfKinematicsNotes) {
  // docs/kinematics.md §3.3, S reading: global max of ‖L̇‖/‖ω‖ = 0.253 m → 2.53 m/s for 10 rad/s.
  RobotGeometry g = seed_robot_geometry();
  g.stj_reading = StjReading::elevation;
  const DesignCheck c = run_design_check(g);
  EXPECT_NEAR(c.constrained_min_actuator_speed, 2.53, 0.005);
}

TEST(RobotDesign, NonSingularWorkspaceGivesTheGridMaximumForce) {
  // Plantarflexion only (θ_dp −40…−20°, θ_ie −5…5°) stays on one side of the singular curve
  // (it crosses θ_ie = 0 at θ_dp > 0 for every setting): det J_q keeps one sign, and the
  // constrained force is the grid maximum of max_i ‖column i of J_q⁻¹‖ · 200 N·m, recomputed
  // here from J_q itself.
  const RobotGeometry g = seed_robot_geometry();
  DesignCheckOptions o;
  o.workspace.theta_dp_deg = {-40.0, -20.0};
  o.workspace.theta_ie_deg = {-5.0, 5.0};
  const DesignCheck c = run_design_check(g, o);
  EXPECT_EQ(c.poses, 21 * 11 * 9);
  EXPECT_FALSE(c.singular_inside_workspace);
  ASSERT_TRUE(std::isfinite(c.constrained_min_actuator_force));
  double force = 0.0;
  bool positive = false, negative = false;
  for (double d1 : {g.d1_range.lo, g.d1_mean, g.d1_range.hi}) {
    for (double d2 : {g.d2_range.lo, g.d2_mean, g.d2_range.hi}) {
      const RobotGeometry gs = with_settings(g, d1, d2);
      for (int a = -40; a <= -20; ++a) {
        for (int e = -5; e <= 5; ++e) {
          const Eigen::Matrix2d jq =
              robot_state(gs, Eigen::Vector2d(a * kRadiansPerDegree, e * kRadiansPerDegree)).constrained_jacobian;
          positive = positive || jq.determinant() > 0;
          negative = negative || jq.determinant() < 0;
          force = std::max(force, 200.0 * jq.inverse().colwise().norm().maxCoeff());
        }
      }
    }
  }
  EXPECT_NE(positive, negative);
  EXPECT_NEAR(c.constrained_min_actuator_force, force, 1e-9 * force);
  EXPECT_EQ(c.constrained_min_actuator_force, c.grid_max_actuator_force);
  // ≈ 13.6 kN: far above the seed's 675 N even where the workspace is not singular.
  EXPECT_NEAR(c.constrained_min_actuator_force, 13.6e3, 0.05e3);
  for (const SettingSingularity& s : c.settings) {
    EXPECT_FALSE(s.sign_change);
    EXPECT_TRUE(s.crossing_theta_dp_deg.empty());
    EXPECT_GT(s.min_sigma, 0.0);
  }
  // The same check scaled: force ∝ torque, speed ∝ angular velocity.
  o.requirements = {100.0, 5.0};
  const DesignCheck half = run_design_check(g, o);
  EXPECT_DOUBLE_EQ(half.constrained_min_actuator_force, 0.5 * c.constrained_min_actuator_force);
  EXPECT_DOUBLE_EQ(half.constrained_min_actuator_speed, 0.5 * c.constrained_min_actuator_speed);
  EXPECT_DOUBLE_EQ(half.seed_min_actuator_speed, 0.5 * c.seed_min_actuator_speed);
  EXPECT_DOUBLE_EQ(half.seed_min_actuator_force, 0.5 * c.seed_min_actuator_force);
}

TEST(RobotDesign, LegLengthRangeAgainstTheSeeds) {
  // The grid's range, pinned to what it computes (1e-5 m: the extremes sit on grid nodes). The
  // seed prints [0.31, 0.56] m; the model's range [0.3373, 0.5686] m is 27 mm longer at the
  // short end and 9 mm at the long end (docs/testing.md): the seed's geometry, as its tables
  // give it, does not reproduce its own printed range.
  const DesignCheck c = run_design_check(seed_robot_geometry());
  const SeedDesignValues seed;
  EXPECT_NEAR(c.leg_length.lo, 0.337265, 1e-5);
  EXPECT_NEAR(c.leg_length.hi, 0.568605, 1e-5);
  EXPECT_NEAR(c.leg_length.lo - seed.leg_length.lo, 0.0273, 1e-4);
  EXPECT_NEAR(c.leg_length.hi - seed.leg_length.hi, 0.0086, 1e-4);
}

}  // namespace
}  // namespace arcid
