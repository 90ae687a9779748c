#include "arcid/experiments/robot_trajectory_csv.hpp"

#include "arcid/experiments/output.hpp"

namespace arcid::exp {

std::string trajectory_csv(const RobotTrajectory& trajectory) {
  CsvTable t({"time_s", "theta_dp_deg", "theta_ie_deg", "omega_rad_s", "leg1_m", "leg2_m",
              "leg1_velocity_mps", "leg2_velocity_mps", "force1_N", "force2_N", "det_jq_m2"});
  for (const TrajectorySample& p : trajectory.samples) {
    t.add(p.time).add(p.angles_deg.x()).add(p.angles_deg.y()).add(p.angular_velocity);
    t.add(p.leg_lengths.x()).add(p.leg_lengths.y()).add(p.leg_velocities.x());
    t.add(p.leg_velocities.y()).add(p.actuator_forces.x()).add(p.actuator_forces.y());
    t.add(p.det_jq);
    t.end_row();
  }
  return t.text();
}

}  // namespace arcid::exp
