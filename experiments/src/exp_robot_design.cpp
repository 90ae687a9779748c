// robot-design — reproduces the dissertation's design numbers of the 2-DOF ankle robot
// (sec. 3.3): leg-length range [0.31, 0.56] m, actuator force ≥ 675 N for 200 N·m and actuator
// speed ≥ 2.1 m/s for 10 rad/s, in the seed's mode and in the constrained mode, with the
// singular curve inside the workspace; plus a sine-sweep exercise (leg lengths, velocities and
// forces over time) for the report's figure. Deterministic: no trials.
#include <chrono>

#include "arcid/experiments/output.hpp"
#include "arcid/experiments/robot_trajectory_csv.hpp"
#include "arcid/kinematics/robot/design_findings.hpp"
#include "arcid/kinematics/robot/design.hpp"
#include "arcid/kinematics/robot/trajectory.hpp"
#include "experiments_list.hpp"

namespace arcid::exp {
namespace {

void run(const RunConfig& cfg, const MethodSet& /*methods*/, const std::filesystem::path& dir) {
  const auto start = std::chrono::steady_clock::now();
  if (cfg.rank != 0) return;
  const RobotGeometry g = seed_robot_geometry();
  DesignCheckOptions options;
  options.step_deg = cfg.quick ? 2.0 : 1.0;
  const DesignCheck d = run_design_check(g, options);
  const SeedDesignValues seed;
  CsvTable t({"mode", "quantity", "unit", "value", "seed"});
  const auto row = [&t](const char* mode, const char* q, const char* unit, double v, double s) {
    t.add(mode).add(q).add(unit).add(v).add(s);
    t.end_row();
  };
  row("geometry", "leg_length_min", "m", d.leg_length.lo, seed.leg_length.lo);
  row("geometry", "leg_length_max", "m", d.leg_length.hi, seed.leg_length.hi);
  row("seed", "a_omega_max", "m", d.a_omega_max, kNaN);
  row("seed", "min_actuator_force", "N", d.seed_min_actuator_force, seed.min_actuator_force);
  row("seed", "min_actuator_speed", "m/s", d.seed_min_actuator_speed, seed.min_actuator_speed);
  row("constrained", "min_actuator_force", "N", d.constrained_min_actuator_force,
      seed.min_actuator_force);
  row("constrained", "min_actuator_speed", "m/s", d.constrained_min_actuator_speed,
      seed.min_actuator_speed);
  row("constrained", "neutral_actuator_force", "N", d.neutral_actuator_force, kNaN);
  row("constrained", "min_singular_value", "m", d.min_singular_value, kNaN);
  row("constrained", "singular_inside_workspace", "bool", d.singular_inside_workspace ? 1 : 0,
      kNaN);
  write_file_atomic(dir / "design.csv", t.text());

  CsvTable s({"d1_m", "d2_m", "sign_change", "min_sigma_m", "crossing_theta_dp_deg"});
  for (const SettingSingularity& setting : d.settings) {
    const double crossing =
        setting.crossing_theta_dp_deg.empty() ? kNaN : setting.crossing_theta_dp_deg.front();
    s.add(setting.d1).add(setting.d2).add(setting.sign_change ? 1 : 0).add(setting.min_sigma);
    s.add(crossing);
    s.end_row();
  }
  write_file_atomic(dir / "singularity.csv", s.text());

  const RobotTrajectory traj = robot_trajectory(g, Exercise{});
  write_file_atomic(dir / "trajectory.csv", trajectory_csv(traj));
  const nlohmann::ordered_json details = {
      // The comparison with the seed's numbers, printed as it is by `arcid robot design`.
      {"findings", design_findings(d, options.requirements)},
      {"options",
       {{"grid_step_deg", options.step_deg},
        {"d_settings", "D1, D2 ∈ {min, mean, max} of the seed's ranges"},
        {"stj_reading", "L (literal 23°/41° line-plane angles, docs/kinematics.md §2.1)"},
        {"assumptions",
         "docs/kinematics.md §2.1 [A]: A_i on the platform plane, z0 = −y_b, "
         "z1 = −u_s, P_f under the ankle, heel point on the midline at sole level"},
        {"trajectory",
         traj.ok() ? "default sine sweep (θdp 0.25 Hz, θie 0.5 Hz)" : std::string(traj.message)}}}};
  write_manifest(dir, "robot-design", "dissertation sec. 3.3 design numbers", cfg, 0, details,
                 {"design.csv", "singularity.csv", "trajectory.csv"},
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace

Experiment robot_design_experiment() {
  return {"robot-design",
          "dissertation sec. 3.3 design numbers",
          "leg lengths, actuator force and speed bounds (seed and constrained modes), "
          "singularities, an exercise trajectory",
          0,
          0,
          &run};
}

}  // namespace arcid::exp
