#include "robot_common.hpp"

#include <stdexcept>

#include "option_checks.hpp"

namespace arcid::cli {

void add_reading_option(CLI::App* cmd, std::string& reading) {
  cmd->add_option("--reading", reading, "STJ reading of the seed's 23°/41°: L, S or P")
      ->capture_default_str();
}

void add_design_options(CLI::App* cmd, DesignArgs& a) {
  add_reading_option(cmd, a.reading);
  // 0.05°: the finest grid that runs in seconds; 10°: the coarsest that still samples the
  // 40° inversion/eversion span at five angles.
  cmd->add_option("--step-deg", a.step_deg, "Workspace grid step, degrees")
      ->capture_default_str()
      ->check(number_in(0.05, 10.0));
  cmd->add_option("--torque", a.torque, "Ankle torque requirement, N·m")
      ->capture_default_str()
      ->check(positive_number());
  cmd->add_option("--angular-velocity", a.angular_velocity, "Angular velocity bound, rad/s")
      ->capture_default_str()
      ->check(positive_number());
  cmd->add_flag("--json", a.json, "Machine-readable output");
}

RobotGeometry geometry_from_reading(const std::string& reading) {
  RobotGeometry g = seed_robot_geometry();
  const auto r = stj_reading_from_string(reading);
  if (!r) throw std::invalid_argument("unknown STJ reading '" + reading + "' (L, S, P)");
  g.stj_reading = *r;
  return g;
}

DesignCheckOptions design_options_from(const DesignArgs& a) {
  DesignCheckOptions o;
  o.step_deg = a.step_deg;
  o.requirements = DesignRequirements{a.torque, a.angular_velocity};
  return o;
}

}  // namespace arcid::cli
