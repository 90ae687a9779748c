// Position kinematics of the 2-DOF ankle robot (dissertation §3.1, eq. 2; docs/kinematics.md §2.1,
// §2.3). Frames, units and signs as in robot/geometry.hpp: metres, radians, base frame O_b;
// joint angles q = (θ_dp, θ_ie) measured from the neutral (standing) pose.
//
// Two equal forms of the platform pose base_T_platform(q):
//   lines: T = Rot(UAJ, θ_dp) · Rot(STJ₀, θ_ie) · Trans(O_p)     (rotations about the axis lines)
//   D-H:   T = T_b · T₀¹(θ₁° + θ_dp) · T₁²(θ₂° + θ_ie) · T_r     (dissertation §3.1, D-H rows)
// Inverse kinematics (eq. 2): L_i = ‖T·A_i − B_i‖. The forward problem (L → q) is solved by
// Newton's method on the two equations.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string_view>
#include <vector>

#include "arcid/kinematics/dh_chain.hpp"
#include "arcid/kinematics/robot/geometry.hpp"
#include "arcid/kinematics/transform.hpp"

namespace arcid {

// The angle ranges of the exercise workspace (dissertation §2.1), degrees.
struct RobotWorkspace {
  Interval theta_dp_deg{-40.0, 30.0};
  Interval theta_ie_deg{-20.0, 20.0};
};

// The passive chain as a standard D-H chain (dh_chain.hpp), derived from the axis lines:
//   base_T_first = T_b: frame 0 on the UAJ at (0, 0, strut_height), z₀ along the UAJ, x₀ = z_b;
//   link 1 (R1, revolute, q = θ_dp): frame 0 → frame 1 by dh_from_lines to the STJ (z₁ along
//     the STJ, x₁ the UAJ-STJ common normal);
//   link 2 (C1, revolute, q = θ_ie): frame 1 → frame 2 with z₂ ∥ z₁ (α₂ = 0) and O₂ = O_p (seed),
//     by dh_row_to_point; its d₂ is the locked slide of C1;
//   last_T_tool = T_r, the platform frame in frame 2 (a rotation: O₂ = O_p).
// The rows' θ are the neutral offsets θ₁°, θ₂°. forward_kinematics(chain, q) is the D-H form.
DhChain robot_chain(const RobotGeometry& g);

// Platform pose in the base frame by the lines form, q = (θ_dp, θ_ie) in radians.
Transform3 base_T_platform(const RobotGeometry& g, const Eigen::Vector2d& q);

// Inverse kinematics (eq. 2): the two leg lengths, m.
Eigen::Vector2d leg_lengths(const RobotGeometry& g, const Eigen::Vector2d& q);

// Status of the forward problem (leg lengths → angles).
enum class RobotStatus {
  ok,                  // a unique solution inside the workspace; q is written
  non_finite_input,    // NaN or infinite leg length; no output
  no_solution,         // no angles inside the workspace reach these lengths; no output
  multiple_solutions,  // several distinct solutions in the workspace; q is the one reached from
                       // (or nearest to) the initial guess, `solutions` lists them all
  singular,            // converged, but det J_q ≈ 0 at the solution: not locally unique
  not_run,
};
std::string_view to_string(RobotStatus status);

struct ForwardOptions {
  // Initial guess of the Newton iteration (its solution is reported when several exist).
  Eigen::Vector2d initial_guess{0.0, 0.0};
  RobotWorkspace workspace{};
  // Extra Newton starts on a starts×starts grid of the workspace, to find other solutions.
  int grid_starts = 5;
  int max_iterations = 50;
  // Leg lengths are O(0.4 m); 1e-12 m is ~1e4 ulp, reached in a few quadratic steps.
  double length_tolerance = 1e-12;
  // Solutions closer than this (rad, 0.006°) are one solution. Away from the singular curve
  // Newton fixes the angles to ~1e-11 rad; on it the residual is quadratic in the angle error,
  // so 1e-12 m leaves √(1e-12 m / L'') ≈ 1e-5 rad (L'' ~ 0.01 m/rad²) of scatter between starts.
  double same_solution_tolerance = 1e-4;
  // |det J_q| below this (m²) is singular: J_q entries are O(0.1 m), det at neutral O(3e-3 m²).
  double singular_det_tolerance = 1e-9;
  // Solutions outside the workspace by more than this (rad) are not physical (joint limits).
  double workspace_margin = 1e-9;
};

struct ForwardSolution {
  RobotStatus status = RobotStatus::not_run;
  std::string_view message = "forward problem was not solved";
  bool output_written = false;    // q is written (ok, multiple_solutions, singular); else NaN
  Eigen::Vector2d q{kNaN, kNaN};  // (θ_dp, θ_ie), rad
  int iterations = 0;             // Newton iterations of the reported solution
  double residual = kNaN;         // ‖L(q) − L‖, m
  // Every distinct solution found in the workspace (the reported q among them).
  std::vector<Eigen::Vector2d> solutions;
  [[nodiscard]] bool ok() const { return status == RobotStatus::ok; }
};

// The forward problem: the angles q that give the leg lengths `lengths` (m).
ForwardSolution solve_forward(const RobotGeometry& g, const Eigen::Vector2d& lengths,
                              const ForwardOptions& options = {});

}  // namespace arcid
