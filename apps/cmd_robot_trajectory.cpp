// `arcid robot trajectory`: leg lengths, velocities and actuator forces over a sine sweep, as
// the CSV of robot_trajectory_csv.hpp (the robot-design experiment's trajectory.csv).
#include <iomanip>
#include <iostream>
#include <stdexcept>

#include "arcid/core/file_io.hpp"
#include "arcid/experiments/robot_trajectory_csv.hpp"
#include "arcid/interchange/json_codec.hpp"
#include "arcid/kinematics/robot/trajectory.hpp"
#include "option_checks.hpp"
#include "robot_common.hpp"

namespace arcid::cli {
namespace {

struct TrajectoryArgs {
  std::string reading = "L";
  double angular_velocity = 10.0;
  bool json = false;
  std::string out;
  double d1 = 0.0483, d2 = 0.0729;
  Exercise exercise;
};

void add_sweep_options(CLI::App* cmd, SineSweep& s, const std::string& joint) {
  cmd->add_option("--" + joint + "-center", s.center_deg, "theta_" + joint + " centre, deg")
      ->capture_default_str()
      ->check(number_in(-90.0, 90.0));
  cmd->add_option("--" + joint + "-amplitude", s.amplitude_deg, "deg")
      ->capture_default_str()
      ->check(number_in(0.0, 90.0));
  cmd->add_option("--" + joint + "-frequency", s.frequency_hz, "Hz")
      ->capture_default_str()
      ->check(number_in(0.0, 100.0));
}

}  // namespace

void add_robot_trajectory_command(CLI::App& robot, int& exit_code) {
  static TrajectoryArgs args;
  auto* traj = robot.add_subcommand(
      "trajectory", "Leg lengths, velocities and actuator forces over a sine-sweep exercise (CSV)");
  add_reading_option(traj, args.reading);
  traj->add_option("--angular-velocity", args.angular_velocity,
                   "Angular velocity bound the sweep must stay under, rad/s")
      ->capture_default_str()
      ->check(positive_number());
  traj->add_flag("--json", args.json, "Summary as JSON (to stderr, or stdout with --out)");
  traj->add_option("--out", args.out, "CSV file (default: standard output)")->check(non_empty());
  traj->add_option("--d1", args.d1, "Setting D1, m")->capture_default_str()->check(number_in(0, 1));
  traj->add_option("--d2", args.d2, "Setting D2, m")->capture_default_str()->check(number_in(0, 1));
  Exercise& e = args.exercise;
  add_sweep_options(traj, e.dp, "dp");
  add_sweep_options(traj, e.ie, "ie");
  traj->add_option("--duration", e.duration, "s")
      ->capture_default_str()
      ->check(number_in(0.0, 1e5, true));
  // 1e7 samples is the library's cap (robot_trajectory.hpp); the product is checked below.
  traj->add_option("--rate", e.sample_rate, "Samples per second")
      ->capture_default_str()
      ->check(number_in(0.0, 1e6, true));
  traj->add_option("--uaj-torque", e.ankle_torques(0), "Ankle torque about the UAJ, N·m")
      ->check(number_in(-1e4, 1e4));
  traj->add_option("--stj-torque", e.ankle_torques(1), "Ankle torque about the STJ, N·m")
      ->check(number_in(-1e4, 1e4));
  traj->callback([&exit_code] {
    const RobotGeometry g = with_settings(geometry_from_reading(args.reading), args.d1, args.d2);
    DesignRequirements requirements;
    requirements.angular_velocity = args.angular_velocity;
    const RobotTrajectory t = robot_trajectory(g, args.exercise, RobotWorkspace{}, requirements);
    if (t.status == TrajectoryStatus::invalid_exercise) {
      throw std::invalid_argument(std::string("invalid exercise: ") + std::string(t.message));
    }
    if (t.ok()) {
      if (args.out.empty()) {
        std::cout << exp::trajectory_csv(t);
      } else {
        write_file_atomic(args.out, exp::trajectory_csv(t));
      }
    }
    std::ostream& report = args.out.empty() ? std::cerr : std::cout;
    if (args.json) {
      report << interchange::trajectory_summary_to_json(t).dump(2) << '\n';
    } else {
      report << std::setprecision(4) << "trajectory: " << to_string(t.status) << " (" << t.message
             << "), " << t.samples.size() << " samples, peak |omega| " << t.peak_angular_velocity
             << " rad/s, peak |Ldot| " << t.peak_leg_speed << " m/s, peak |tau| "
             << t.peak_actuator_force << " N\n";
    }
    exit_code = t.ok() ? 0 : 1;
  });
}

}  // namespace arcid::cli
