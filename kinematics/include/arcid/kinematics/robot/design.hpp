// Design check of the 2-DOF ankle robot over its workspace (dissertation §3.3;
// docs/kinematics.md §3.3-3.4): leg-length range, actuator force for the ankle torque requirement
// and actuator speed for the angular-velocity requirement, in the seed's mode and in the
// constrained mode.
//
// Grid [ASSUMP, docs/kinematics.md §3.4]: θ_dp × θ_ie at `step_deg` over the workspace, × every
// (D1, D2) of the given lists (default {min, mean, max} of the geometry's ranges).
//
// Seed mode (what reproduces the seed's 2.1 m/s and 675 N): a_ω = max over the grid of
//   √λmax(C) (m); minimum actuator speed = ω_req · a_ω (a norm ‖L̇‖, m/s) and minimum actuator
//   force = m_req / a_ω / √2 (‖τ‖ ≥ ‖m‖/a_ω shared equally by the two actuators, N).
//   Both are best-case bounds: the pose where an actuator needs the least is used.
// Constrained mode (the twists the passive chain allows; J_q = J⁻¹S): minimum actuator speed =
//   ω_req · max over the grid of the largest ‖L̇‖/‖ω‖; minimum actuator force = Q_req · max over
//   the grid of max_i ‖column i of J_q⁻¹‖ (the single-actuator force needed to hold any ankle
//   torque of norm Q_req at every pose), infinite when det J_q changes sign inside the workspace.
#pragma once

#include <vector>

#include "arcid/kinematics/robot/geometry.hpp"
#include "arcid/kinematics/robot/kinematics.hpp"

namespace arcid {

// Requirements of the dissertation (§2.2): the ankle torque the platform must handle and the
// platform's angular velocity bound.
struct DesignRequirements {
  double ankle_torque = 200.0;     // N·m
  double angular_velocity = 10.0;  // rad/s
};

// The dissertation's reported results (§3.3).
struct SeedDesignValues {
  Interval leg_length{0.31, 0.56};    // m
  double min_actuator_force = 675.0;  // N
  double min_actuator_speed = 2.1;    // m/s
};

struct DesignCheckOptions {
  RobotWorkspace workspace{};
  // 2° already agrees with 1° to 1e-4 (docs/kinematics.md §3.4); 1° is the default.
  double step_deg = 1.0;
  std::vector<double> d1_values;  // m; empty: {d1_range.lo, d1_mean, d1_range.hi}
  std::vector<double> d2_values;  // m; empty: {d2_range.lo, d2_mean, d2_range.hi}
  DesignRequirements requirements{};
};

// A grid point: angles in degrees, settings in metres.
struct DesignPose {
  double theta_dp_deg = kNaN;
  double theta_ie_deg = kNaN;
  double d1 = kNaN;
  double d2 = kNaN;
};

// One (D1, D2) setting: does det J_q change sign on the grid, and where does the singular curve
// cross θ_ie = 0 (bisection between grid neighbours, degrees; empty if not in the range).
struct SettingSingularity {
  double d1 = kNaN;
  double d2 = kNaN;
  bool sign_change = false;
  double min_sigma = kNaN;                    // min σ_min(J_q) over this setting's grid, m
  std::vector<double> crossing_theta_dp_deg;  // at θ_ie = 0 (or the workspace's middle θ_ie)
};

struct DesignCheck {
  int poses = 0;                    // grid points evaluated
  Interval leg_length{kNaN, kNaN};  // m
  DesignPose at_shortest, at_longest;
  // Seed mode.
  double a_omega_max = kNaN;         // max √λmax(C) over the grid, m
  double a_omega_max_lowest = kNaN;  // min over the grid of √λmax(C), m (pose-wise worst case)
  DesignPose at_a_omega_max;
  double seed_min_actuator_force = kNaN;  // N
  double seed_min_actuator_speed = kNaN;  // m/s
  // Constrained mode.
  double speed_ratio_max = kNaN;                 // max ‖L̇‖/‖ω‖ over the grid, m
  double constrained_min_actuator_speed = kNaN;  // m/s
  double force_per_torque_max = kNaN;            // grid max of max_i ‖col_i J_q⁻¹‖, 1/m
  double grid_max_actuator_force = kNaN;         // ankle_torque · force_per_torque_max, N
  double constrained_min_actuator_force = kNaN;  // N; +∞ if singular inside the workspace
  double neutral_actuator_force = kNaN;  // the same need at neutral, setting (g.d1, g.d2), N
  double min_singular_value = kNaN;      // min σ_min(J_q) over the grid, m
  DesignPose at_min_singular_value;
  bool singular_inside_workspace = false;  // det J_q changes sign for some setting
  std::vector<SettingSingularity> settings;
};

// A step_deg that is not positive, or finer than 1e-5 of the angle spans, gives no grid:
// poses == 0, results NaN.
DesignCheck run_design_check(const RobotGeometry& g, const DesignCheckOptions& options = {});

}  // namespace arcid
