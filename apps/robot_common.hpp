// Options and printing shared by the `arcid robot` subcommands (design, tune, trajectory).
#pragma once

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <string>

#include "arcid/kinematics/robot/design.hpp"
#include "arcid/kinematics/robot/geometry.hpp"

namespace arcid::cli {

// The design check's options (design and tune run it).
struct DesignArgs {
  std::string reading = "L";
  double step_deg = 1.0;
  double torque = 200.0;
  double angular_velocity = 10.0;
  bool json = false;
};

void add_reading_option(CLI::App* cmd, std::string& reading);
void add_design_options(CLI::App* cmd, DesignArgs& a);  // --reading, --step-deg, ..., --json

// The seed's geometry with the STJ reading `reading`; std::invalid_argument if unknown.
RobotGeometry geometry_from_reading(const std::string& reading);
DesignCheckOptions design_options_from(const DesignArgs& a);

// The design check as text: assumptions, grid, computed beside the seed, findings.
void print_design(std::ostream& os, const DesignCheck& c, const RobotGeometry& g,
                  const DesignCheckOptions& o);

void add_robot_design_command(CLI::App& robot, int& exit_code);
void add_robot_tune_command(CLI::App& robot, int& exit_code);
void add_robot_trajectory_command(CLI::App& robot, int& exit_code);

}  // namespace arcid::cli
