// Velocity and force transmission of the 2-DOF ankle robot (dissertation §3.1 eq. 3, §3.2
// eqs. 4-6; Merlet 2006; Kim & Choi 1999; docs/kinematics.md §2.5, §3).
//
// Twists t = [v_Op; ω] of the platform (velocity of the point O_p and angular velocity, base
// frame, m/s and rad/s); wrenches F = [f; m] at O_p (N, N·m).
//   Inverse Jacobian (eq. 3): row i = [n_iᵀ, (n_i × (O_p − A_i))ᵀ], n_i = (A_i − B_i)/L_i,
//     so L̇ = J⁻¹ t (normalised Plücker vectors of the legs, moment about O_p); F = J⁻ᵀ τ.
//   M = J⁻ᵀ J⁻¹ = [[A, B], [Bᵀ, C]] (eq. 4), 6×6 of rank 2.
//   Passive twists S = [ξ_UAJ, ξ_STJ] (6×2), ξ = [u × (O_p − p); u] for the axis (p, u) at
//     the current pose: t = S q̇. Constrained Jacobian J_q = J⁻¹ S (2×2, m): L̇ = J_q q̇ and the
//     torques Q about the two ankle axes (N·m) need actuator forces τ = J_q⁻ᵀ Q.
#pragma once

#include <Eigen/Core>
#include <array>

#include "arcid/kinematics/robot/geometry.hpp"
#include "arcid/kinematics/transform.hpp"

namespace arcid {

using InverseJacobian = Eigen::Matrix<double, 2, 6>;
using PassiveTwists = Eigen::Matrix<double, 6, 2>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// Everything at one pose q = (θ_dp, θ_ie), base frame.
struct RobotState {
  Eigen::Vector2d q{kNaN, kNaN};
  Transform3 base_T_platform = Transform3::Identity();
  Eigen::Vector3d platform_origin{kNaN, kNaN, kNaN};               // O_p
  std::array<Eigen::Vector3d, 2> platform_points{};                // A_i in the base frame
  std::array<Eigen::Vector3d, 2> leg_directions{};                 // n_i, unit
  Eigen::Vector2d leg_lengths{kNaN, kNaN};                         // L_i, m
  Axis3 uaj;                                                       // R1 (fixed)
  Axis3 stj;                                                       // C1 at this pose
  InverseJacobian inverse_jacobian = InverseJacobian::Zero();      // J⁻¹ (eq. 3)
  PassiveTwists passive_twists = PassiveTwists::Zero();            // S
  Eigen::Matrix2d constrained_jacobian = Eigen::Matrix2d::Zero();  // J_q = J⁻¹ S, m
};

RobotState robot_state(const RobotGeometry& g, const Eigen::Vector2d& q);

// M and its blocks (eq. 4).
struct KinetostaticMatrix {
  Matrix6d m = Matrix6d::Zero();
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();  // linear-velocity block, dimensionless
  Eigen::Matrix3d b = Eigen::Matrix3d::Zero();  // coupling block, m
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();  // angular block, m²
};
KinetostaticMatrix kinetostatic_matrix(const InverseJacobian& inverse_jacobian);

// Seed mode (eqs. 5-6 as the seed applies them; docs/kinematics.md §3.3). M has rank 2, so every
// λmin of A and C is 0 and only the largest eigenvalues give finite bounds:
//   ‖L̇‖ ≤ √λmax(A)·‖v‖ (pure translation), ‖L̇‖ ≤ √λmax(C)·‖ω‖ (pure rotation),
//   ‖τ‖ ≥ ‖m‖/√λmax(C) (a moment m with the force left free), likewise ‖τ‖ ≥ ‖f‖/√λmax(A).
struct SeedModeBounds {
  double a_v_max = kNaN;      // √λmax(A), dimensionless
  double a_omega_max = kNaN;  // √λmax(C) = a_m,max, m
};
SeedModeBounds seed_mode_bounds(const KinetostaticMatrix& m);

// Constrained mode: J_q at one pose (docs/kinematics.md §2.5, §3.3).
struct ConstrainedBounds {
  double determinant = kNaN;  // det J_q, m²; its sign change marks a singular curve
  double sigma_max = kNaN;    // singular values of J_q, m
  double sigma_min = kNaN;
  // ‖L̇‖/‖ω‖ over the feasible twists: √λ of J_qᵀJ_q x = λ (UᵀU) x, U the angular rows of S, m.
  double speed_ratio_max = kNaN;
  double speed_ratio_min = kNaN;
  // Largest single-actuator force per unit ankle torque ‖Q‖: max_i ‖column i of J_q⁻¹‖, 1/m.
  double force_per_torque_max = kNaN;
};
ConstrainedBounds constrained_bounds(const RobotState& state);

// τ = J_q⁻ᵀ Q: actuator forces (N) that balance the torques Q about the UAJ and STJ (N·m).
// NaN when J_q is singular.
Eigen::Vector2d actuator_forces(const Eigen::Matrix2d& constrained_jacobian,
                                const Eigen::Vector2d& ankle_torques);

}  // namespace arcid
