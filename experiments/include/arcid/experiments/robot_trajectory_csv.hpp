// The robot trajectory's CSV schema, written by `arcid robot trajectory` and by the robot-design
// experiment alike: one row per sample, columns
//   time_s, theta_dp_deg, theta_ie_deg, omega_rad_s (platform ‖ω‖), leg1_m, leg2_m,
//   leg1_velocity_mps, leg2_velocity_mps, force1_N, force2_N (actuator forces), det_jq_m2.
#pragma once

#include <string>

#include "arcid/kinematics/robot/trajectory.hpp"

namespace arcid::exp {

std::string trajectory_csv(const RobotTrajectory& trajectory);

}  // namespace arcid::exp
