#include "arcid/kinematics/robot/trajectory.hpp"
#include "arcid/core/units.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "arcid/kinematics/robot/jacobian.hpp"

namespace arcid {

namespace {

// A cap that keeps the sample count an int and the memory use sane (~1 GB).
constexpr double kMaxSamples = 1e7;

double value_deg(const SineSweep& s, double t) {
  return s.center_deg +
         s.amplitude_deg * std::sin(2 * std::numbers::pi * s.frequency_hz * t + s.phase_rad);
}

double rate_deg(const SineSweep& s, double t) {
  const double w = 2 * std::numbers::pi * s.frequency_hz;
  return s.amplitude_deg * w * std::cos(w * t + s.phase_rad);
}

bool finite(const SineSweep& s) {
  return std::isfinite(s.center_deg) && std::isfinite(s.amplitude_deg) &&
         std::isfinite(s.frequency_hz) && std::isfinite(s.phase_rad);
}

}  // namespace

std::string_view to_string(TrajectoryStatus status) {
  switch (status) {
    case TrajectoryStatus::ok:
      return "ok";
    case TrajectoryStatus::invalid_exercise:
      return "invalid_exercise";
    case TrajectoryStatus::outside_workspace:
      return "outside_workspace";
    case TrajectoryStatus::too_fast:
      return "too_fast";
    case TrajectoryStatus::not_run:
      return "not_run";
  }
  return "unknown";
}

RobotTrajectory robot_trajectory(const RobotGeometry& g, const Exercise& e, const RobotWorkspace& w,
                                 const DesignRequirements& r) {
  RobotTrajectory out;
  if (!finite(e.dp) || !finite(e.ie) || !e.ankle_torques.allFinite() ||
      !std::isfinite(e.duration) || !std::isfinite(e.sample_rate) || e.duration <= 0.0 ||
      e.sample_rate <= 0.0 || e.duration * e.sample_rate > kMaxSamples) {
    out.status = TrajectoryStatus::invalid_exercise;
    out.message =
        "exercise values not finite, duration or sample rate not positive, or too many samples";
    return out;
  }
  // The analytic extremes center ± |amplitude|, not only the samples' values.
  const auto within = [](const SineSweep& s, const Interval& range) {
    // 1e-9° absorbs the rounding of center ± amplitude exactly at a range end.
    return s.center_deg - std::abs(s.amplitude_deg) >= range.lo - 1e-9 &&
           s.center_deg + std::abs(s.amplitude_deg) <= range.hi + 1e-9;
  };
  if (!within(e.dp, w.theta_dp_deg) || !within(e.ie, w.theta_ie_deg)) {
    out.status = TrajectoryStatus::outside_workspace;
    out.message = "the sweep leaves the workspace angle ranges";
    return out;
  }
  const int n = static_cast<int>(std::floor(e.duration * e.sample_rate + 1e-9)) + 1;
  std::vector<TrajectorySample> samples;
  samples.reserve(static_cast<std::size_t>(n));
  out.peak_angular_velocity = 0.0;
  out.peak_leg_speed = 0.0;
  out.peak_actuator_force = 0.0;
  for (int k = 0; k < n; ++k) {
    TrajectorySample s;
    s.time = k / e.sample_rate;
    s.angles_deg = Eigen::Vector2d(value_deg(e.dp, s.time), value_deg(e.ie, s.time));
    const Eigen::Vector2d q = s.angles_deg * kRadiansPerDegree;
    const Eigen::Vector2d qdot =
        Eigen::Vector2d(rate_deg(e.dp, s.time), rate_deg(e.ie, s.time)) * kRadiansPerDegree;
    const RobotState state = robot_state(g, q);
    s.angular_velocity = (state.passive_twists.bottomRows<3>() * qdot).norm();
    s.leg_lengths = state.leg_lengths;
    s.leg_velocities = state.constrained_jacobian * qdot;
    s.actuator_forces = actuator_forces(state.constrained_jacobian, e.ankle_torques);
    s.det_jq = state.constrained_jacobian.determinant();
    if (!samples.empty() && samples.back().det_jq * s.det_jq <= 0.0) {
      out.crosses_singular_curve = true;
    }
    out.peak_angular_velocity = std::max(out.peak_angular_velocity, s.angular_velocity);
    out.peak_leg_speed = std::max(out.peak_leg_speed, s.leg_velocities.cwiseAbs().maxCoeff());
    if (s.actuator_forces.allFinite()) {
      out.peak_actuator_force =
          std::max(out.peak_actuator_force, s.actuator_forces.cwiseAbs().maxCoeff());
    }
    samples.push_back(s);
  }
  if (out.peak_angular_velocity > r.angular_velocity) {
    out.status = TrajectoryStatus::too_fast;
    out.message = "the platform's angular velocity exceeds the bound";
    out.samples.clear();
    return out;
  }
  out.samples = std::move(samples);
  out.status = TrajectoryStatus::ok;
  out.output_written = true;
  out.message = out.crosses_singular_curve
                    ? "computed; the exercise crosses the singular curve det J_q = 0"
                    : "computed";
  return out;
}

}  // namespace arcid
