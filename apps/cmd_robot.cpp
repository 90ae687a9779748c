// `arcid robot design|tune|trajectory`: the 2-DOF ankle robot's design check, patient tuning and
// exercise trajectories (dissertation §3; docs/kinematics.md §2-3).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "arcid/core/units.hpp"
#include "arcid/kinematics/ankle/model.hpp"
#include "arcid/kinematics/robot/design.hpp"
#include "arcid/kinematics/robot/geometry.hpp"
#include "arcid/kinematics/robot/trajectory.hpp"
#include "arcid/kinematics/robot/tuning.hpp"
#include "commands.hpp"
#include "json_io.hpp"

namespace arcid::cli {

namespace {

using json = nlohmann::ordered_json;

// Options shared by the three subcommands.
struct RobotArgs {
  std::string reading = "L";
  double step_deg = 1.0;
  double torque = 200.0;
  double angular_velocity = 10.0;
  bool json = false;
};

void add_shared_options(CLI::App* cmd, RobotArgs& a) {
  cmd->add_option("--reading", a.reading, "STJ reading of the seed's 23°/41°: L, S or P")
      ->capture_default_str();
  cmd->add_option("--step-deg", a.step_deg, "Workspace grid step, degrees")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--torque", a.torque, "Ankle torque requirement, N·m")->capture_default_str();
  cmd->add_option("--angular-velocity", a.angular_velocity, "Angular velocity bound, rad/s")
      ->capture_default_str();
  cmd->add_flag("--json", a.json, "Machine-readable output");
}

RobotGeometry geometry_from(const RobotArgs& a) {
  RobotGeometry g = seed_robot_geometry();
  const auto reading = stj_reading_from_string(a.reading);
  if (!reading) throw std::invalid_argument("unknown STJ reading '" + a.reading + "' (L, S, P)");
  g.stj_reading = *reading;
  return g;
}

DesignCheckOptions design_options_from(const RobotArgs& a) {
  DesignCheckOptions o;
  o.step_deg = a.step_deg;
  o.requirements = DesignRequirements{a.torque, a.angular_velocity};
  return o;
}

std::string reading_description(StjReading r) {
  switch (r) {
    case StjReading::literal:
      return "L (true line-plane angles)";
    case StjReading::elevation:
      return "S (41° true elevation, 23° azimuth of the horizontal projection)";
    case StjReading::projections:
      return "P (both angles are projections, Isman-Inman)";
  }
  return "?";
}

// Every named assumption in force, as sentences (docs/kinematics.md §2.1 [A]).
std::vector<std::string> assumptions(const RobotGeometry& g) {
  std::ostringstream stj, heel, points, origin;
  const Eigen::Vector3d u = stj_direction(g.stj_reading, g.stj_angle_xz_deg, g.stj_angle_xy_deg);
  stj << std::setprecision(4) << "STJ reading " << reading_description(g.stj_reading) << ": u_s = ("
      << u.x() << ", " << u.y() << ", " << u.z() << ")";
  points << "A_i at height " << g.platform_point_height << " m above the platform plane";
  origin << "O_p directly under the ankle, x offset " << g.platform_origin_x << " m";
  heel << "STJ through the heel point (-D1, " << g.heel_point_y << ", sole + "
       << g.heel_point_height << ") m";
  return {
      stj.str(),
      "base frame at the centre of the base plate: x forward, y left (medial), z up",
      points.str(),
      g.dorsiflexion_positive ? "z0 = -y_b: +theta_dp is dorsiflexion"
                              : "z0 = +y_b: +theta_dp is plantarflexion",
      g.eversion_positive ? "z1 = -u_s: +theta_ie is eversion"
                          : "z1 = +u_s: +theta_ie is inversion",
      origin.str(),
      heel.str(),
      "C1's slide locked at the patient setting (Grübler mobility 2)",
  };
}

json pose_json(const DesignPose& p) {
  return {{"theta_dp_deg", p.theta_dp_deg},
          {"theta_ie_deg", p.theta_ie_deg},
          {"d1_m", p.d1},
          {"d2_m", p.d2}};
}

// Half a unit of the last printed digit of the seed's values: what "reproduces" means.
bool agrees(double computed, double seed, double half_unit) {
  return std::abs(computed - seed) <= half_unit;
}

std::vector<std::string> design_notes(const DesignCheck& c, const DesignRequirements& r) {
  const SeedDesignValues seed;
  std::vector<std::string> notes;
  std::ostringstream s;
  s << std::setprecision(4);
  if (agrees(c.leg_length.lo, seed.leg_length.lo, 0.005) &&
      agrees(c.leg_length.hi, seed.leg_length.hi, 0.005)) {
    s << "The leg-length range agrees with the seed's [0.31, 0.56] m.";
  } else {
    s << "The leg-length range [" << c.leg_length.lo << ", " << c.leg_length.hi
      << "] m differs from the seed's [0.31, 0.56] m: the seed does not say where the joint "
         "centres A_i, B_i sit relative to the platform and base planes nor where the platform "
         "is under the ankle, so the range rests on the assumptions listed; the extremes are at "
         "theta_dp = "
      << c.at_shortest.theta_dp_deg << " and " << c.at_longest.theta_dp_deg << " deg.";
  }
  notes.push_back(s.str());
  s.str("");
  const bool seed_requirements = r.ankle_torque == 200.0 && r.angular_velocity == 10.0;
  if (seed_requirements && c.settings.size() == 1) {
    s << "At this single setting seed mode needs " << c.seed_min_actuator_force << " N and "
      << c.seed_min_actuator_speed
      << " m/s; the seed's 675 N and 2.1 m/s are extremes over the whole D1, D2 range.";
  } else if (seed_requirements) {
    const bool force_ok = agrees(c.seed_min_actuator_force, seed.min_actuator_force, 0.5);
    const bool speed_ok = agrees(c.seed_min_actuator_speed, seed.min_actuator_speed, 0.05);
    s << "Seed mode (max over the workspace of sqrt(lambda_max(C)) = " << c.a_omega_max << " m) "
      << (force_ok && speed_ok ? "reproduces" : "does not reproduce")
      << " the seed's 675 N and 2.1 m/s to their printed digits";
    if (!force_ok) s << " (the force rounds to " << std::lround(c.seed_min_actuator_force) << " N)";
    s << ". These are best-case bounds: M has rank 2, so only the largest eigenvalue gives a "
         "finite bound, and the seed takes it at the most favourable pose (the least favourable "
         "pose has sqrt(lambda_max(C)) = "
      << c.a_omega_max_lowest << " m).";
  } else {
    s << "The requirements differ from the seed's 200 N·m and 10 rad/s, so its values are not "
         "comparable.";
  }
  notes.push_back(s.str());
  s.str("");
  s << "The constrained mode restricts the platform to the twists the passive chain allows "
       "(J_q = J^-1 S): the speed bound becomes "
    << c.constrained_min_actuator_speed << " m/s";
  if (c.singular_inside_workspace) {
    s << ", and det J_q changes sign inside the workspace (min sigma(J_q) = "
      << c.min_singular_value << " m at theta_dp = " << c.at_min_singular_value.theta_dp_deg
      << " deg, theta_ie = " << c.at_min_singular_value.theta_ie_deg
      << " deg), so no finite actuator force holds every ankle torque of " << r.ankle_torque
      << " N·m throughout the workspace (the grid's largest need is " << c.grid_max_actuator_force
      << " N; at neutral " << c.neutral_actuator_force << " N).";
  } else {
    s << " and the force bound " << c.constrained_min_actuator_force
      << " N; det J_q keeps its sign (closest approach sigma_min = " << c.min_singular_value
      << " m).";
  }
  notes.push_back(s.str());
  return notes;
}

json design_json(const DesignCheck& c, const RobotGeometry& g, const DesignCheckOptions& o) {
  const SeedDesignValues seed;
  const RobotMobility mob = robot_mobility();
  json settings = json::array();
  for (const SettingSingularity& s : c.settings) {
    settings.push_back({{"d1_m", s.d1},
                        {"d2_m", s.d2},
                        {"singular_inside_workspace", s.sign_change},
                        {"min_singular_value_m", s.min_sigma},
                        {"singular_theta_dp_deg_at_mid_theta_ie", s.crossing_theta_dp_deg}});
  }
  return {
      {"reading", to_string(g.stj_reading)},
      {"assumptions", assumptions(g)},
      {"mobility",
       {{"bodies", mob.bodies},
        {"joints", mob.joints},
        {"joint_freedoms", mob.joint_freedoms},
        {"mobility", mob.mobility},
        {"seed_bodies", mob.seed_bodies},
        {"seed_joints", mob.seed_joints},
        {"seed_mobility", mob.seed_mobility},
        {"free_slide_mobility", mob.free_slide_mobility}}},
      {"grid",
       {{"theta_dp_deg", {o.workspace.theta_dp_deg.lo, o.workspace.theta_dp_deg.hi}},
        {"theta_ie_deg", {o.workspace.theta_ie_deg.lo, o.workspace.theta_ie_deg.hi}},
        {"step_deg", o.step_deg},
        {"poses", c.poses}}},
      {"requirements",
       {{"ankle_torque_Nm", o.requirements.ankle_torque},
        {"angular_velocity_rad_s", o.requirements.angular_velocity}}},
      {"leg_length_m", {c.leg_length.lo, c.leg_length.hi}},
      {"seed_mode",
       {{"min_actuator_force_N", c.seed_min_actuator_force},
        {"min_actuator_speed_mps", c.seed_min_actuator_speed},
        {"a_omega_max_m", c.a_omega_max},
        {"at_a_omega_max", pose_json(c.at_a_omega_max)},
        {"a_omega_max_lowest_m", c.a_omega_max_lowest}}},
      {"constrained_mode",
       {{"min_actuator_force_N", c.constrained_min_actuator_force},  // null when infinite
        {"min_actuator_speed_mps", c.constrained_min_actuator_speed},
        {"min_singular_value_m", c.min_singular_value},
        {"singular_inside_workspace", c.singular_inside_workspace},
        {"at_min_singular_value", pose_json(c.at_min_singular_value)},
        {"grid_max_actuator_force_N", c.grid_max_actuator_force},
        {"neutral_actuator_force_N", c.neutral_actuator_force},
        {"settings", settings}}},
      {"seed",
       {{"leg_length_m", {seed.leg_length.lo, seed.leg_length.hi}},
        {"min_actuator_force_N", seed.min_actuator_force},
        {"min_actuator_speed_mps", seed.min_actuator_speed}}},
      {"notes", design_notes(c, o.requirements)},
  };
}

void print_design(std::ostream& os, const DesignCheck& c, const RobotGeometry& g,
                  const DesignCheckOptions& o) {
  const SeedDesignValues seed;
  const RobotMobility mob = robot_mobility();
  os << std::setprecision(4);
  os << "assumptions:\n";
  for (const std::string& a : assumptions(g)) os << "  - " << a << '\n';
  os << "mobility    N = 6(" << mob.bodies << " - " << mob.joints << " - 1) + "
     << mob.joint_freedoms << " = " << mob.mobility << " (seed: n = " << mob.seed_bodies
     << ", j = " << mob.seed_joints << ", N = " << mob.seed_mobility
     << "; with C1's slide free N = " << mob.free_slide_mobility << ")\n";
  os << "grid        theta_dp [" << o.workspace.theta_dp_deg.lo << ", "
     << o.workspace.theta_dp_deg.hi << "] x theta_ie [" << o.workspace.theta_ie_deg.lo << ", "
     << o.workspace.theta_ie_deg.hi << "] deg at " << o.step_deg << " deg, " << c.settings.size()
     << " (D1, D2) settings: " << c.poses << " poses\n\n";
  os << std::left << std::setw(40) << "" << std::setw(22) << "computed"
     << "seed\n";
  std::ostringstream range;
  range << std::setprecision(4) << '[' << c.leg_length.lo << ", " << c.leg_length.hi << ']';
  os << std::setw(40) << "leg length (m)" << std::setw(22) << range.str() << "[0.31, 0.56]\n";
  os << "seed mode (max sqrt(lambda_max(C)) = " << c.a_omega_max << " m)\n";
  os << std::setw(40) << "  min actuator force (N)" << std::setw(22) << c.seed_min_actuator_force
     << seed.min_actuator_force << '\n';
  os << std::setw(40) << "  min actuator speed (m/s)" << std::setw(22) << c.seed_min_actuator_speed
     << seed.min_actuator_speed << '\n';
  os << "constrained mode (J_q = J^-1 S)\n";
  os << std::setw(40) << "  min actuator force (N)" << std::setw(22)
     << c.constrained_min_actuator_force << seed.min_actuator_force << '\n';
  os << std::setw(40) << "  min actuator speed (m/s)" << std::setw(22)
     << c.constrained_min_actuator_speed << seed.min_actuator_speed << '\n';
  os << std::setw(40) << "  min singular value of J_q (m)" << c.min_singular_value << '\n';
  os << std::setw(40) << "  singular inside workspace"
     << (c.singular_inside_workspace ? "yes" : "no") << '\n';
  for (const SettingSingularity& s : c.settings) {
    os << "    D1 = " << s.d1 << " m, D2 = " << s.d2
       << " m: " << (s.sign_change ? "det J_q changes sign" : "det J_q keeps its sign")
       << ", min sigma " << s.min_sigma << " m";
    if (!s.crossing_theta_dp_deg.empty()) {
      os << ", det = 0 at theta_dp =";
      for (double x : s.crossing_theta_dp_deg) os << ' ' << x;
      os << " deg (theta_ie = 0)";
    }
    os << '\n';
  }
  os << std::right << "\nnotes:\n";
  for (const std::string& n : design_notes(c, o.requirements)) os << "  - " << n << '\n';
}

// --- tune ---

Eigen::Vector3d vector3_from(const json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3) throw std::invalid_argument(what + " must be [x, y, z]");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    if (!j[static_cast<std::size_t>(i)].is_number()) {
      throw std::invalid_argument(what + " must hold numbers");
    }
    v(i) = j[static_cast<std::size_t>(i)].get<double>();
  }
  return v;
}

Axis3 axis_from(const json& axes, const std::string& name) {
  if (!axes.contains(name)) throw std::invalid_argument("axes." + name + " missing");
  const json& a = axes.at(name);
  if (!a.is_object() || !a.contains("point") || !a.contains("direction")) {
    throw std::invalid_argument("axes." + name + " needs \"point\" and \"direction\"");
  }
  return Axis3{vector3_from(a.at("point"), "axes." + name + ".point"),
               vector3_from(a.at("direction"), "axes." + name + ".direction")};
}

Transform3 rigid_transform_from(const json& rows, const std::string& path) {
  const std::string what = path + ": frame.sole_T_input must be 4 rows of 4 numbers";
  if (!rows.is_array() || rows.size() != 4) throw std::invalid_argument(what);
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    const json& row = rows[static_cast<std::size_t>(r)];
    if (!row.is_array() || row.size() != 4) throw std::invalid_argument(what);
    for (int c = 0; c < 4; ++c) {
      const json& x = row[static_cast<std::size_t>(c)];
      if (!x.is_number()) throw std::invalid_argument(what);
      m(r, c) = x.get<double>();
    }
  }
  // 1e-9: a rotation typed with 10 significant digits is orthonormal to about that.
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9 ||
      R.determinant() < 0.0 || !m.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1))) {
    throw std::invalid_argument(path + ": frame.sole_T_input is not a rigid transform");
  }
  Transform3 T = Transform3::Identity();
  T.matrix() = m;
  return T;
}

// Reads the axes written by `arcid identify --json` ({"axes": {"uaj": {point, direction},
// "stj": {...}}}) plus two optional blocks this command defines:
//   "units": "mm" | "m"   the input's length unit (default `default_units`);
//   "frame": {"sole_T_input": 4×4 rows}   the rigid transform from the input (digitizer) frame
//     into the sole frame of robot/tuning.hpp, translation in the input's unit, or
//   "frame": {"heel": p, "toe": p, "medial": p}   three digitized sole landmarks defining it
//     (sole_frame_from_landmarks); default identity: the input is in the sole frame.
PatientAxes read_patient_axes(const std::string& path, const std::string& default_units) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(path + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.contains("axes") || !j.at("axes").is_object()) {
    throw std::invalid_argument(path + ": no \"axes\" object");
  }
  PatientAxes p{axis_from(j.at("axes"), "uaj"), axis_from(j.at("axes"), "stj")};
  const std::string units = j.value("units", default_units);
  if (units != "mm" && units != "m") {
    throw std::invalid_argument(path + ": units must be \"mm\" or \"m\"");
  }
  Transform3 sole_T_input = Transform3::Identity();
  if (j.contains("frame")) {
    const json& frame = j.at("frame");
    if (frame.is_object() && frame.contains("sole_T_input")) {
      sole_T_input = rigid_transform_from(frame.at("sole_T_input"), path);
    } else if (frame.is_object() && frame.contains("heel") && frame.contains("toe") &&
               frame.contains("medial")) {
      const auto landmarks = sole_frame_from_landmarks(
          vector3_from(frame.at("heel"), "frame.heel"), vector3_from(frame.at("toe"), "frame.toe"),
          vector3_from(frame.at("medial"), "frame.medial"));
      if (!landmarks) {
        throw std::invalid_argument(path + ": frame landmarks are coincident or collinear");
      }
      sole_T_input = *landmarks;
    } else {
      throw std::invalid_argument(
          path + ": frame needs \"sole_T_input\" or \"heel\", \"toe\", \"medial\"");
    }
  }
  const double scale = units == "mm" ? 1e-3 : 1.0;
  for (Axis3* a : {&p.uaj, &p.stj}) {
    a->point = sole_T_input * a->point * scale;
    a->direction = sole_T_input.linear() * a->direction;
  }
  return p;
}

json axis_json(const Axis3& a) {
  return {{"point", to_json_array(a.point)}, {"direction", to_json_array(a.direction)}};
}

json misalignment_json(const AxisMisalignment& m) {
  return {{"angle_deg", m.angle / kRadiansPerDegree},
          {"distance_m", m.distance},
          {"max_distance_m", m.max_distance}};
}

// --- trajectory ---

void write_trajectory_csv(std::ostream& os, const RobotTrajectory& t) {
  os << "t_s,theta_dp_deg,theta_ie_deg,omega_rad_s,L1_m,L2_m,Ldot1_mps,Ldot2_mps,tau1_N,tau2_N,"
        "det_jq_m2\n";
  os << std::setprecision(10);
  for (const TrajectorySample& s : t.samples) {
    os << s.time << ',' << s.angles_deg(0) << ',' << s.angles_deg(1) << ',' << s.angular_velocity
       << ',' << s.leg_lengths(0) << ',' << s.leg_lengths(1) << ',' << s.leg_velocities(0) << ','
       << s.leg_velocities(1) << ',' << s.actuator_forces(0) << ',' << s.actuator_forces(1) << ','
       << s.det_jq << '\n';
  }
}

// Written to a temporary name and renamed, so a killed run leaves no half-written file.
void write_file_atomically(const std::string& path, const RobotTrajectory& t) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    write_trajectory_csv(out, t);
    if (!out) throw std::runtime_error("error writing " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

void add_robot_command(CLI::App& app, int& exit_code) {
  auto* robot = app.add_subcommand("robot", "The 2-DOF ankle rehabilitation robot (seed §3)");
  robot->require_subcommand(1);

  static RobotArgs design_args;
  auto* design = robot->add_subcommand(
      "design", "Design check over the workspace: leg lengths, actuator force and speed");
  add_shared_options(design, design_args);
  design->callback([&exit_code] {
    const RobotGeometry g = geometry_from(design_args);
    const DesignCheckOptions o = design_options_from(design_args);
    const DesignCheck c = run_design_check(g, o);
    if (design_args.json) {
      std::cout << design_json(c, g, o).dump(2) << '\n';
    } else {
      print_design(std::cout, c, g, o);
    }
    exit_code = 0;
  });

  struct TuneArgs {
    RobotArgs shared;
    std::string axes;
    bool ankle_model = false;
    std::string units = "mm";
    bool no_clamp = false;
    bool keep_foot_direction = false;
  };
  static TuneArgs tune_args;
  auto* tune = robot->add_subcommand(
      "tune", "D1, D2 settings that align the robot's axes with a patient's identified axes");
  add_shared_options(tune, tune_args.shared);
  auto* axes_opt = tune->add_option(
      "--axes", tune_args.axes, "JSON with \"axes\": {\"uaj\", \"stj\"} (arcid identify --json)");
  auto* model_opt = tune->add_flag("--ankle-model", tune_args.ankle_model,
                                   "Use the default (Dul & Johnson) ankle model's axes instead");
  axes_opt->excludes(model_opt);
  tune->add_option("--units", tune_args.units,
                   "Length unit of the axes file when it has no \"units\" (mm or m)")
      ->capture_default_str()
      ->check(CLI::IsMember({"mm", "m"}));
  tune->add_flag("--keep-foot-direction", tune_args.keep_foot_direction,
                 "Do not turn the foot to make its malleolar line parallel to R1");
  tune->add_flag("--no-clamp", tune_args.no_clamp, "Keep settings outside the adjustable ranges");
  tune->callback([&exit_code] {
    if (tune_args.axes.empty() && !tune_args.ankle_model) {
      throw std::invalid_argument("robot tune needs --axes FILE or --ankle-model");
    }
    const RobotGeometry g = geometry_from(tune_args.shared);
    const PatientAxes patient = tune_args.ankle_model
                                    ? patient_axes_from_ankle_model(AnkleModel{})
                                    : read_patient_axes(tune_args.axes, tune_args.units);
    TuningOptions o;
    o.clamp_to_ranges = !tune_args.no_clamp;
    o.rotate_foot_to_uaj = !tune_args.keep_foot_direction;
    o.design = design_options_from(tune_args.shared);
    const RobotTuning t = tune_robot(g, patient, o);
    const bool written = t.output_written;
    if (tune_args.shared.json) {
      json out = {
          {"status", to_string(t.status)},
          {"message", t.message},
          {"input", tune_args.ankle_model ? "ankle model (Dul & Johnson)" : tune_args.axes},
          {"frame", "sole frame: origin on the sole, x forward, y left, z up (m)"},
          {"patient_axes_sole", {{"uaj", axis_json(patient.uaj)}, {"stj", axis_json(patient.stj)}}},
          {"d1_m", t.d1},
          {"d2_m", t.d2},
          {"d1_exact_m", t.d1_exact},
          {"d2_exact_m", t.d2_exact},
          {"d1_range_m", {g.d1_range.lo, g.d1_range.hi}},
          {"d2_range_m", {g.d2_range.lo, g.d2_range.hi}}};
      if (written) {
        out["foot_rotation_deg"] = t.foot_rotation / kRadiansPerDegree;
        out["foot_offset_m"] = to_json_array(t.foot_offset);
        out["misalignment"] = {{"uaj", misalignment_json(t.uaj)},
                               {"stj", misalignment_json(t.stj)}};
        out["design"] = design_json(t.design, with_settings(g, t.d1, t.d2), o.design);
      }
      std::cout << out.dump(2) << '\n';
    } else {
      std::cout << std::setprecision(4) << "status      " << to_string(t.status) << " ("
                << t.message << ")\n";
      if (written) {
        std::cout << "D1          " << t.d1 << " m (exact " << t.d1_exact << ", range ["
                  << g.d1_range.lo << ", " << g.d1_range.hi << "])\n"
                  << "D2          " << t.d2 << " m (exact " << t.d2_exact << ", range ["
                  << g.d2_range.lo << ", " << g.d2_range.hi << "])\n"
                  << "foot        turned " << t.foot_rotation / kRadiansPerDegree
                  << " deg about the vertical, slid " << t.foot_offset.x() << " m along x_p\n"
                  << "UAJ         " << t.uaj.angle / kRadiansPerDegree << " deg, distance "
                  << t.uaj.distance << " m (max " << t.uaj.max_distance << " m)\n"
                  << "STJ         " << t.stj.angle / kRadiansPerDegree << " deg, distance "
                  << t.stj.distance << " m (max " << t.stj.max_distance << " m)\n\n"
                  << "design check at this setting:\n";
        print_design(std::cout, t.design, with_settings(g, t.d1, t.d2), o.design);
      }
    }
    exit_code = t.status == TuningStatus::ok ? 0 : 1;
  });

  struct TrajectoryArgs {
    RobotArgs shared;
    std::string out;
    double d1 = 0.0483, d2 = 0.0729;
    Exercise exercise;
  };
  static TrajectoryArgs traj_args;
  auto* traj = robot->add_subcommand(
      "trajectory", "Leg lengths, velocities and actuator forces over a sine-sweep exercise (CSV)");
  add_shared_options(traj, traj_args.shared);
  traj->add_option("--out", traj_args.out, "CSV file (default: standard output)");
  traj->add_option("--d1", traj_args.d1, "Setting D1, m")->capture_default_str();
  traj->add_option("--d2", traj_args.d2, "Setting D2, m")->capture_default_str();
  Exercise& e = traj_args.exercise;
  traj->add_option("--dp-center", e.dp.center_deg, "theta_dp centre, deg")->capture_default_str();
  traj->add_option("--dp-amplitude", e.dp.amplitude_deg, "deg")->capture_default_str();
  traj->add_option("--dp-frequency", e.dp.frequency_hz, "Hz")->capture_default_str();
  traj->add_option("--ie-center", e.ie.center_deg, "theta_ie centre, deg")->capture_default_str();
  traj->add_option("--ie-amplitude", e.ie.amplitude_deg, "deg")->capture_default_str();
  traj->add_option("--ie-frequency", e.ie.frequency_hz, "Hz")->capture_default_str();
  traj->add_option("--duration", e.duration, "s")->capture_default_str();
  traj->add_option("--rate", e.sample_rate, "Samples per second")->capture_default_str();
  traj->add_option("--uaj-torque", e.ankle_torques(0), "Ankle torque about the UAJ, N·m");
  traj->add_option("--stj-torque", e.ankle_torques(1), "Ankle torque about the STJ, N·m");
  traj->callback([&exit_code] {
    const RobotGeometry g =
        with_settings(geometry_from(traj_args.shared), traj_args.d1, traj_args.d2);
    const RobotTrajectory t = robot_trajectory(
        g, traj_args.exercise, RobotWorkspace{},
        DesignRequirements{traj_args.shared.torque, traj_args.shared.angular_velocity});
    if (t.ok()) {
      if (traj_args.out.empty()) {
        write_trajectory_csv(std::cout, t);
      } else {
        write_file_atomically(traj_args.out, t);
      }
    }
    std::ostream& report = traj_args.out.empty() ? std::cerr : std::cout;
    if (traj_args.shared.json) {
      report << json{{"status", to_string(t.status)},
                     {"message", t.message},
                     {"samples", t.samples.size()},
                     {"peak_angular_velocity_rad_s", t.peak_angular_velocity},
                     {"peak_leg_speed_mps", t.peak_leg_speed},
                     {"peak_actuator_force_N", t.peak_actuator_force},
                     {"crosses_singular_curve", t.crosses_singular_curve}}
                    .dump(2)
             << '\n';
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
