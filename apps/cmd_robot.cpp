// `arcid robot design|tune|trajectory`: the 2-DOF ankle robot's design check, patient tuning and
// exercise trajectories (dissertation §3; docs/kinematics.md §2-3). This file registers the group
// and the design check; tune and trajectory have their own files.
#include <iostream>

#include "arcid/interchange/json_codec.hpp"
#include "commands.hpp"
#include "robot_common.hpp"

namespace arcid::cli {

void add_robot_design_command(CLI::App& robot, int& exit_code) {
  static DesignArgs args;
  auto* design = robot.add_subcommand(
      "design", "Design check over the workspace: leg lengths, actuator force and speed");
  add_design_options(design, args);
  design->callback([&exit_code] {
    const RobotGeometry g = geometry_from_reading(args.reading);
    const DesignCheckOptions o = design_options_from(args);
    const DesignCheck c = run_design_check(g, o);
    if (args.json) {
      std::cout << interchange::design_check_to_json(c, g, o).dump(2) << '\n';
    } else {
      print_design(std::cout, c, g, o);
    }
    exit_code = 0;
  });
}

void add_robot_command(CLI::App& app, int& exit_code) {
  auto* robot = app.add_subcommand("robot", "The 2-DOF ankle rehabilitation robot (seed §3)");
  robot->require_subcommand(1);
  add_robot_design_command(*robot, exit_code);
  add_robot_tune_command(*robot, exit_code);
  add_robot_trajectory_command(*robot, exit_code);
}

}  // namespace arcid::cli
