// Inverse Jacobian, M = J⁻ᵀJ⁻¹, seed-mode and constrained-mode bounds, checked against finite
// differences of the inverse kinematics and against first-principles formulas.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "arcid/core/units.hpp"
#include "arcid/kinematics/robot/jacobian.hpp"
#include "arcid/kinematics/robot/kinematics.hpp"
#include "eigen_assert.hpp"

namespace arcid {
namespace {

// Central differences with h = 1e-6: truncation O(h²·L''') ~ 1e-12, rounding O(ε·L/h) ~ 1e-10.
constexpr double kStep = 1e-6;
constexpr double kFiniteDifferenceTolerance = 1e-8;

const Eigen::Vector2d kPoses[] = {{0, 0},
                                  {-40 * kRadiansPerDegree, -20 * kRadiansPerDegree},
                                  {30 * kRadiansPerDegree, 20 * kRadiansPerDegree},
                                  {-15 * kRadiansPerDegree, 10 * kRadiansPerDegree},
                                  {20 * kRadiansPerDegree, -15 * kRadiansPerDegree}};

RobotGeometry geometry(StjReading reading, double d1, double d2) {
  RobotGeometry g = with_settings(seed_robot_geometry(), d1, d2);
  g.stj_reading = reading;
  return g;
}

// Leg lengths after moving the platform by the twist t·h (v of O_p, ω) from pose q.
Eigen::Vector2d lengths_after_twist(const RobotGeometry& g, const Eigen::Vector2d& q,
                                    const Eigen::Matrix<double, 6, 1>& t, double h) {
  const Transform3 T = base_T_platform(g, q);
  const Eigen::Vector3d origin = T.translation();
  const Eigen::Vector3d w = t.tail<3>() * h;
  const Eigen::Matrix3d R = w.norm() > 0
                                ? Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix()
                                : Eigen::Matrix3d::Identity();
  Eigen::Vector2d lengths;
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3d a = T * platform_point(g, i);
    const Eigen::Vector3d moved = origin + t.head<3>() * h + R * (a - origin);
    lengths(i) = (moved - g.base_points[static_cast<std::size_t>(i)]).norm();
  }
  return lengths;
}

TEST(RobotJacobian, InverseJacobianMatchesFiniteDifferencesOfLegLengths) {
  const RobotGeometry g = geometry(StjReading::literal, 0.0483, 0.0729);
  for (const Eigen::Vector2d& q : kPoses) {
    const RobotState s = robot_state(g, q);
    for (int k = 0; k < 6; ++k) {
      const Eigen::Matrix<double, 6, 1> t = Eigen::Matrix<double, 6, 1>::Unit(k);
      const Eigen::Vector2d fd =
          (lengths_after_twist(g, q, t, kStep) - lengths_after_twist(g, q, t, -kStep)) /
          (2 * kStep);
      ARCID_EXPECT_NEAR(s.inverse_jacobian.col(k), fd, kFiniteDifferenceTolerance);
    }
  }
}

TEST(RobotJacobian, ConstrainedJacobianIsTheDerivativeOfTheInverseKinematics) {
  for (StjReading r : {StjReading::literal, StjReading::elevation, StjReading::projections}) {
    for (double d1 : {0.035, 0.056}) {
      const RobotGeometry g = geometry(r, d1, 0.093);
      for (const Eigen::Vector2d& q : kPoses) {
        Eigen::Matrix2d fd;
        for (int k = 0; k < 2; ++k) {
          const Eigen::Vector2d dq = Eigen::Vector2d::Unit(k) * kStep;
          fd.col(k) = (leg_lengths(g, q + dq) - leg_lengths(g, q - dq)) / (2 * kStep);
        }
        ARCID_EXPECT_NEAR(robot_state(g, q).constrained_jacobian, fd, kFiniteDifferenceTolerance);
      }
    }
  }
}

TEST(RobotJacobian, MIsSymmetricPositiveSemidefiniteOfRankTwo) {
  const RobotGeometry g = geometry(StjReading::literal, 0.0483, 0.0729);
  for (const Eigen::Vector2d& q : kPoses) {
    const KinetostaticMatrix k = kinetostatic_matrix(robot_state(g, q).inverse_jacobian);
    EXPECT_EQ((k.m - k.m.transpose()).cwiseAbs().maxCoeff(), 0.0);
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(k.m);
    const Eigen::VectorXd lambda = eig.eigenvalues();  // ascending
    // Entries are O(1); the four null eigenvalues are rounding, a few ulp of the largest.
    const double null_tolerance = 1e-14 * lambda(5);
    for (int i = 0; i < 4; ++i) EXPECT_LT(std::abs(lambda(i)), null_tolerance) << i;
    EXPECT_GT(lambda(4), 1e-6);
    // Blocks are the corners of M.
    ARCID_EXPECT_NEAR(k.b, (k.m.topRightCorner<3, 3>()), 0.0);
    ARCID_EXPECT_NEAR(k.b.transpose(), (k.m.bottomLeftCorner<3, 3>()), 0.0);
  }
}

TEST(RobotJacobian, SeedModeBoundsFromFirstPrinciples) {
  // Independent of robot_state: the legs' unit vectors n_i and moments m_i = n_i × (O_p − A_i)
  // from the pose alone. λmax(A) = λmax(NᵀN) = 1 + |n₁·n₂| for N = [n₁ n₂]; λmax(C) is the larger
  // root of the 2×2 Gram matrix of the moments, λ = (tr + √(tr² − 4 det))/2.
  for (StjReading r : {StjReading::literal, StjReading::elevation}) {
    const RobotGeometry g = geometry(r, 0.056, 0.054);
    for (const Eigen::Vector2d& q : kPoses) {
      const Transform3 T = base_T_platform(g, q);
      Eigen::Vector3d n[2], m[2];
      for (int i = 0; i < 2; ++i) {
        const Eigen::Vector3d a = T * platform_point(g, i);
        n[i] = (a - g.base_points[static_cast<std::size_t>(i)]).normalized();
        m[i] = n[i].cross(T.translation() - a);
      }
      const double av = std::sqrt(1 + std::abs(n[0].dot(n[1])));
      const double tr = m[0].squaredNorm() + m[1].squaredNorm();
      const double det = m[0].squaredNorm() * m[1].squaredNorm() - std::pow(m[0].dot(m[1]), 2);
      const double aw = std::sqrt((tr + std::sqrt(tr * tr - 4 * det)) / 2);
      const SeedModeBounds b =
          seed_mode_bounds(kinetostatic_matrix(robot_state(g, q).inverse_jacobian));
      EXPECT_NEAR(b.a_v_max, av, 1e-14);
      EXPECT_NEAR(b.a_omega_max, aw, 1e-14);
    }
  }
}

TEST(RobotJacobian, ConstrainedStaticsByVirtualWorkAndSpeedRatioByBruteForce) {
  const RobotGeometry g = geometry(StjReading::elevation, 0.0483, 0.0729);
  for (const Eigen::Vector2d& q : kPoses) {
    const RobotState s = robot_state(g, q);
    const Eigen::Vector2d torques(200.0, -35.0);
    const Eigen::Vector2d tau = actuator_forces(s.constrained_jacobian, torques);
    // Virtual work: τ·L̇ = Q·q̇ for every q̇, i.e. J_qᵀ τ = Q.
    ARCID_EXPECT_NEAR(s.constrained_jacobian.transpose() * tau, torques, 1e-9);
    // ‖L̇‖/‖ω‖ over the directions of q̇ (ω = U q̇): the extremes found by a 1e5-step sweep of
    // the half circle agree with the generalized eigenvalues to O(step²) ~ 1e-9 relative.
    const ConstrainedBounds b = constrained_bounds(s);
    const Eigen::Matrix<double, 3, 2> u = s.passive_twists.bottomRows<3>();
    double lo = INFINITY, hi = 0;
    for (int k = 0; k < 100000; ++k) {
      const double phi = std::numbers::pi * k / 100000;
      const Eigen::Vector2d qdot(std::cos(phi), std::sin(phi));
      const double ratio = (s.constrained_jacobian * qdot).norm() / (u * qdot).norm();
      lo = std::min(lo, ratio);
      hi = std::max(hi, ratio);
    }
    EXPECT_NEAR(b.speed_ratio_max, hi, 1e-7 * hi);
    EXPECT_NEAR(b.speed_ratio_min, lo, 1e-7 * hi);
    // The largest single-actuator force per unit torque is attained along some torque direction.
    double worst = 0;
    for (int k = 0; k < 100000; ++k) {
      const double phi = std::numbers::pi * k / 100000;
      worst = std::max(worst, actuator_forces(s.constrained_jacobian,
                                              Eigen::Vector2d(std::cos(phi), std::sin(phi)))
                                  .cwiseAbs()
                                  .maxCoeff());
    }
    EXPECT_NEAR(b.force_per_torque_max, worst, 1e-7 * worst);
  }
}

TEST(RobotJacobian, NeutralConstrainedJacobianOfKinematicsNotes) {
  // docs/kinematics.md §2.5, S reading, mean D: J_q ≈ [[0.154, 0.066], [0.154, 0.047]] m,
  // σ = 0.232 and 0.0125 m; 200 N·m about the STJ alone needs ≈ ±10.6 kN per actuator.
  const RobotState s = robot_state(geometry(StjReading::elevation, 0.0483, 0.0729), {0, 0});
  Eigen::Matrix2d printed;
  printed << 0.154, 0.066, 0.154, 0.047;
  ARCID_EXPECT_NEAR(s.constrained_jacobian, printed, 5e-4);
  const ConstrainedBounds b = constrained_bounds(s);
  EXPECT_NEAR(b.sigma_max, 0.232, 5e-4);
  EXPECT_NEAR(b.sigma_min, 0.0125, 5e-5);
  const Eigen::Vector2d tau = actuator_forces(s.constrained_jacobian, {0, 200});
  EXPECT_NEAR(std::abs(tau(0)), 10.6e3, 50);
  EXPECT_NEAR(tau(0), -tau(1), 1e-9 * std::abs(tau(0)));
}

TEST(RobotJacobian, DeterminantChangesSignInsideTheWorkspace) {
  // docs/kinematics.md §2.5: det J_q changes sign near θ_dp ≈ 10-25° in all three readings at
  // mean D.
  for (StjReading r : {StjReading::literal, StjReading::elevation, StjReading::projections}) {
    const RobotGeometry g = geometry(r, 0.0483, 0.0729);
    const double at0 = robot_state(g, {0, 0}).constrained_jacobian.determinant();
    const double at30 =
        robot_state(g, {30 * kRadiansPerDegree, 0}).constrained_jacobian.determinant();
    EXPECT_LT(at0 * at30, 0.0) << to_string(r);
  }
}

}  // namespace
}  // namespace arcid
