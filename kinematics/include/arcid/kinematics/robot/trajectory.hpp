// Exercise trajectories of the 2-DOF ankle robot: from sampled ankle angles θ_dp(t), θ_ie(t) to
// the leg lengths, leg velocities and actuator forces over time (dissertation §3.2-3.3: "the
// actuator velocities and forces can be computed").
//
// Units: seconds, degrees for the exercise description and the angle samples, metres, m/s, N,
// N·m. Leg velocities L̇ = J_q q̇ (exact, from the analytic q̇ of the sine sweep); actuator forces
// τ = J_q⁻ᵀ Q hold the constant torques Q about the UAJ and STJ that the patient exerts against
// the platform (an isotonic exercise). Near the singular curve det J_q = 0 the forces grow
// without bound; the trajectory reports whether it crosses that curve.
#pragma once

#include <Eigen/Core>
#include <string_view>
#include <vector>

#include "arcid/kinematics/robot/design.hpp"
#include "arcid/kinematics/robot/geometry.hpp"
#include "arcid/kinematics/robot/kinematics.hpp"

namespace arcid {

// θ(t) = center + amplitude·sin(2π·frequency·t + phase), degrees.
struct SineSweep {
  double center_deg = 0.0;
  double amplitude_deg = 0.0;
  double frequency_hz = 0.0;
  double phase_rad = 0.0;
};

struct Exercise {
  // Defaults: the full θ_dp range [−40°, 30°] at 0.25 Hz and the full θ_ie range at 0.5 Hz
  // (peak ‖ω‖ ≈ 1.4 rad/s, well inside the 10 rad/s bound).
  SineSweep dp{-5.0, 35.0, 0.25, 0.0};
  SineSweep ie{0.0, 20.0, 0.5, 0.0};
  double duration = 4.0;                     // s
  double sample_rate = 100.0;                // Hz
  Eigen::Vector2d ankle_torques{20.0, 5.0};  // Q about the UAJ and the STJ, N·m
};

struct TrajectorySample {
  double time = 0.0;                            // s
  Eigen::Vector2d angles_deg{kNaN, kNaN};       // θ_dp, θ_ie
  double angular_velocity = kNaN;               // ‖ω‖ of the platform, rad/s
  Eigen::Vector2d leg_lengths{kNaN, kNaN};      // m
  Eigen::Vector2d leg_velocities{kNaN, kNaN};   // m/s
  Eigen::Vector2d actuator_forces{kNaN, kNaN};  // N (NaN exactly at a singular pose)
  double det_jq = kNaN;                         // det J_q, m²
};

enum class TrajectoryStatus {
  ok,
  invalid_exercise,   // non-finite values, duration or sample rate ≤ 0, > 1e7 samples; none
  outside_workspace,  // the sweep leaves the angle ranges; no samples
  too_fast,           // the platform's ‖ω‖ exceeds the angular-velocity bound; no samples
  not_run,            // robot_trajectory was not called
};
std::string_view to_string(TrajectoryStatus status);

struct RobotTrajectory {
  TrajectoryStatus status = TrajectoryStatus::not_run;
  std::string_view message = "trajectory was not computed";
  bool output_written = false;  // `samples` and the peaks are written (status ok)
  std::vector<TrajectorySample> samples;
  double peak_angular_velocity = kNaN;  // rad/s
  double peak_leg_speed = kNaN;         // max |L̇_i|, m/s
  double peak_actuator_force = kNaN;    // max |τ_i| over the samples, N
  bool crosses_singular_curve = false;  // det J_q changes sign between samples
  [[nodiscard]] bool ok() const { return status == TrajectoryStatus::ok; }
};

RobotTrajectory robot_trajectory(const RobotGeometry& g, const Exercise& exercise,
                                 const RobotWorkspace& workspace = {},
                                 const DesignRequirements& requirements = {});

}  // namespace arcid
