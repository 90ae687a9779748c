#include "arcid/kinematics/robot/jacobian.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "arcid/kinematics/robot/kinematics.hpp"

namespace arcid {

namespace {

Eigen::Matrix<double, 6, 1> line_twist(const Axis3& axis, const Eigen::Vector3d& origin) {
  Eigen::Matrix<double, 6, 1> xi;
  xi << axis.direction.cross(origin - axis.point), axis.direction;
  return xi;
}

double sqrt_largest_eigenvalue(const Eigen::Matrix3d& symmetric) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(symmetric, Eigen::EigenvaluesOnly);
  // Rank-deficient PSD blocks can give eigenvalues of −1e-17: clamp before the root.
  return std::sqrt(std::max(0.0, eig.eigenvalues().maxCoeff()));
}

}  // namespace

RobotState robot_state(const RobotGeometry& g, const Eigen::Vector2d& q) {
  RobotState s;
  s.q = q;
  s.base_T_platform = base_T_platform(g, q);
  s.platform_origin = s.base_T_platform.translation();
  s.uaj = uaj_axis(g);
  const Axis3 stj0 = stj_axis_neutral(g);
  const Transform3 uaj_rotation = rotation_about_line(s.uaj, q(0));
  s.stj = Axis3{uaj_rotation * stj0.point, uaj_rotation.linear() * stj0.direction};
  for (int i = 0; i < 2; ++i) {
    const auto k = static_cast<std::size_t>(i);
    s.platform_points[k] = s.base_T_platform * platform_point(g, i);
    const Eigen::Vector3d leg = s.platform_points[k] - g.base_points[k];
    s.leg_lengths(i) = leg.norm();
    s.leg_directions[k] = leg / s.leg_lengths(i);
    s.inverse_jacobian.row(i) << s.leg_directions[k].transpose(),
        s.leg_directions[k].cross(s.platform_origin - s.platform_points[k]).transpose();
  }
  s.passive_twists.col(0) = line_twist(s.uaj, s.platform_origin);
  s.passive_twists.col(1) = line_twist(s.stj, s.platform_origin);
  s.constrained_jacobian = s.inverse_jacobian * s.passive_twists;
  return s;
}

KinetostaticMatrix kinetostatic_matrix(const InverseJacobian& inverse_jacobian) {
  KinetostaticMatrix k;
  k.m = inverse_jacobian.transpose() * inverse_jacobian;
  k.a = k.m.topLeftCorner<3, 3>();
  k.b = k.m.topRightCorner<3, 3>();
  k.c = k.m.bottomRightCorner<3, 3>();
  return k;
}

SeedModeBounds seed_mode_bounds(const KinetostaticMatrix& m) {
  return SeedModeBounds{sqrt_largest_eigenvalue(m.a), sqrt_largest_eigenvalue(m.c)};
}

ConstrainedBounds constrained_bounds(const RobotState& state) {
  ConstrainedBounds b;
  const Eigen::Matrix2d& jq = state.constrained_jacobian;
  b.determinant = jq.determinant();
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(jq);
  b.sigma_max = svd.singularValues()(0);
  b.sigma_min = svd.singularValues()(1);
  // ω = U q̇ with U the angular rows of S; UᵀU is positive definite unless the axes are parallel.
  const Eigen::Matrix<double, 3, 2> u = state.passive_twists.bottomRows<3>();
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> gen(
      jq.transpose() * jq, u.transpose() * u, Eigen::EigenvaluesOnly);
  b.speed_ratio_min = std::sqrt(std::max(0.0, gen.eigenvalues()(0)));
  b.speed_ratio_max = std::sqrt(std::max(0.0, gen.eigenvalues()(1)));
  if (b.sigma_min > 0.0) {
    const Eigen::Matrix2d inv = jq.inverse();
    b.force_per_torque_max = std::max(inv.col(0).norm(), inv.col(1).norm());
  } else {
    b.force_per_torque_max = std::numeric_limits<double>::infinity();
  }
  return b;
}

Eigen::Vector2d actuator_forces(const Eigen::Matrix2d& constrained_jacobian,
                                const Eigen::Vector2d& ankle_torques) {
  const Eigen::FullPivLU<Eigen::Matrix2d> lu(constrained_jacobian.transpose());
  if (!lu.isInvertible()) return Eigen::Vector2d::Constant(kNaN);
  return lu.solve(ankle_torques);
}

}  // namespace arcid
