#include "arcid/core/units.hpp"
#include "arcid/interchange/json_codec.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "arcid/core/residuals.hpp"
#include "arcid/kinematics/robot/design_findings.hpp"

namespace arcid::interchange {
namespace {


// A number, or NaN for the null that NaN was written as.
double number_from(const Json& j, const std::string& where) {
  if (j.is_null()) return kNaN;
  if (!j.is_number()) throw std::invalid_argument(where + " must be a number");
  return j.get<double>();
}

const Json& field(const Json& j, const char* name, const std::string& where) {
  if (!j.is_object() || !j.contains(name)) {
    throw std::invalid_argument(where + "." + name + " missing");
  }
  return j.at(name);
}

Eigen::VectorXd vector_from(const Json& j, const std::string& where, Eigen::Index size = -1) {
  if (!j.is_array() || (size >= 0 && static_cast<Eigen::Index>(j.size()) != size)) {
    throw std::invalid_argument(where + (size == 3 ? " must be [x, y, z]" : " must be an array"));
  }
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) {
    v(static_cast<Eigen::Index>(i)) = number_from(j[i], where + "[" + std::to_string(i) + "]");
  }
  return v;
}

Eigen::Vector3d vector3_from(const Json& j, const std::string& where) {
  return vector_from(j, where, 3);
}

Json dh_to_json(const char* joint, const DhParameters& p, const DhParameters& sd) {
  return {{"joint", joint},
          {"theta_deg", p.theta * kDegreesPerRadian},
          {"d", p.d},
          {"a", p.a},
          {"alpha_deg", p.alpha * kDegreesPerRadian},
          {"sd",
           {{"theta_deg", sd.theta * kDegreesPerRadian},
            {"d", sd.d},
            {"a", sd.a},
            {"alpha_deg", sd.alpha * kDegreesPerRadian}}}};
}

DhParameters dh_from_json(const Json& j, const std::string& where) {
  return {number_from(field(j, "theta_deg", where), where) / kDegreesPerRadian,
          number_from(field(j, "d", where), where), number_from(field(j, "a", where), where),
          number_from(field(j, "alpha_deg", where), where) / kDegreesPerRadian};
}

Json fit_to_json(const AxisEstimate& e, Points3 points) {
  const bool written = e.fit.summary.output_written;
  return {{"status", to_string(e.fit.summary.status)},
          {"message", e.fit.summary.message},
          {"points", points.cols()},
          {"center", to_json_array(e.fit.circle.center)},
          {"normal", to_json_array(e.fit.circle.normal)},
          {"radius", e.fit.circle.radius},
          {"iterations", e.fit.summary.iterations},
          {"rms_residual", written ? rms(circle3_distances(points, e.fit.circle)) : kNaN},
          {"noise_sigma", e.noise_sigma},
          {"direction_sd_deg", e.direction_sd * kDegreesPerRadian},
          {"point_sd", e.point_sd}};
}

Json pose_to_json(const DesignPose& p) {
  return {{"theta_dp_deg", p.theta_dp_deg},
          {"theta_ie_deg", p.theta_ie_deg},
          {"d1_m", p.d1},
          {"d2_m", p.d2}};
}

DesignPose pose_from_json(const Json& j, const std::string& where) {
  return {number_from(field(j, "theta_dp_deg", where), where),
          number_from(field(j, "theta_ie_deg", where), where),
          number_from(field(j, "d1_m", where), where), number_from(field(j, "d2_m", where), where)};
}

Interval interval_from(const Json& j, const std::string& where) {
  const Eigen::VectorXd v = vector_from(j, where, 2);
  return {v(0), v(1)};
}

bool bool_from(const Json& j, const std::string& where) {
  if (!j.is_boolean()) throw std::invalid_argument(where + " must be true or false");
  return j.get<bool>();
}

Json misalignment_to_json(const AxisMisalignment& m) {
  return {{"angle_deg", m.angle * kDegreesPerRadian},
          {"distance_m", m.distance},
          {"max_distance_m", m.max_distance}};
}

Eigen::Matrix4d matrix4_from(const Json& rows, const std::string& where) {
  const std::string what = where + " must be 4 rows of 4 numbers";
  if (!rows.is_array() || rows.size() != 4) throw std::invalid_argument(what);
  Eigen::Matrix4d m;
  for (std::size_t r = 0; r < 4; ++r) {
    if (!rows[r].is_array() || rows[r].size() != 4) throw std::invalid_argument(what);
    for (std::size_t c = 0; c < 4; ++c) {
      if (!rows[r][c].is_number()) throw std::invalid_argument(what);
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c].get<double>();
    }
  }
  return m;
}

}  // namespace

Json axis_to_json(const Axis3& axis) {
  return {{"point", to_json_array(axis.point)}, {"direction", to_json_array(axis.direction)}};
}

Axis3 axis_from_json(const Json& j, const std::string& where) {
  if (!j.is_object() || !j.contains("point") || !j.contains("direction")) {
    throw std::invalid_argument(where + " needs \"point\" and \"direction\"");
  }
  return Axis3{vector3_from(j.at("point"), where + ".point"),
               vector3_from(j.at("direction"), where + ".direction")};
}

Json observability_to_json(const Observability& o, const std::string& jacobian) {
  return {{"singular_values", to_json_array(o.singular_values)},
          {"rank", o.rank},
          {"noise_amplification_index", o.o4},
          {"condition_number", o.condition_number},
          {"o1", o.o1},
          {"o2", o.o2},
          {"o3", o.o3},
          {"o4", o.o4},
          {"o5", o.o5},
          {"column_scaled", true},
          {"jacobian", jacobian}};
}

Observability observability_from_json(const Json& j, const std::string& where) {
  Observability o;
  o.singular_values = vector_from(field(j, "singular_values", where), where + ".singular_values");
  const Json& rank = field(j, "rank", where);
  if (!rank.is_number_integer()) throw std::invalid_argument(where + ".rank must be an integer");
  o.rank = rank.get<int>();
  o.condition_number = number_from(field(j, "condition_number", where), where);
  o.o1 = number_from(field(j, "o1", where), where);
  o.o2 = number_from(field(j, "o2", where), where);
  o.o3 = number_from(field(j, "o3", where), where);
  o.o4 = number_from(field(j, "o4", where), where);
  o.o5 = number_from(field(j, "o5", where), where);
  return o;
}

Json identification_to_json(const TwoAxisIdentification& id, const IdentificationInput& in) {
  return {
      {"status", to_string(id.summary.status)},
      {"message", id.summary.message},
      {"plane_method", in.plane_method},
      {"circle_method", in.circle_method},
      // Not "units": that is the patient-axes reader's override, which this must not pre-empt
      // when the files' unit is unknown ("input").
      {"length_unit", in.unit ? std::string(to_string(*in.unit)) : std::string("input")},
      {"angle_unit", "deg"},
      {"reference_frame", "input (digitizer)"},  // "frame" is the sole-frame block
      {"axes", {{"uaj", axis_to_json(id.uaj.axis)}, {"stj", axis_to_json(id.stj.axis)}}},
      {"fits",
       {{"uaj", fit_to_json(id.uaj, in.dorsi_plantarflexion)},
        {"stj", fit_to_json(id.stj, in.inversion_eversion)}}},
      {"angle_deg", id.angle * kDegreesPerRadian},
      {"angle_sd_deg", id.angle_sd * kDegreesPerRadian},
      {"distance", id.distance},
      {"distance_sd", id.distance_sd},
      {"common_normal",
       {{"kind", to_string(id.common_normal.kind)},
        {"foot_uaj", to_json_array(id.common_normal.foot_first)},
        {"foot_stj", to_json_array(id.common_normal.foot_second)}}},
      {"neutral_marker", to_json_array(id.neutral_marker)},
      {"dh",
       {{"convention", "standard: A = Rz(theta) Tz(d) Tx(a) Rx(alpha)"},
        {"base",
         {{"origin", to_json_array(id.base.origin)},
          {"x", to_json_array(id.base.x)},
          {"z", to_json_array(id.base.z)}}},
        {"rows",
         {dh_to_json("uaj", id.dh[0], id.dh_sd[0]), dh_to_json("stj", id.dh[1], id.dh_sd[1])}}}},
      {"uncertainty",
       "1-sigma, linearised: Gauss-Newton covariance of each circle propagated by central "
       "differences"},
      {"observability",
       {{"uaj", observability_to_json(id.uaj.observability, kCircle3JacobianName)},
        {"stj", observability_to_json(id.stj.observability, kCircle3JacobianName)}}}};
}

TwoAxisIdentification identification_from_json(const Json& j) {
  const std::string where = "identification";
  TwoAxisIdentification id;
  const Json& status = field(j, "status", where);
  const auto parsed =
      status.is_string() ? fit_status_from_string(status.get<std::string>()) : std::nullopt;
  if (!parsed) throw std::invalid_argument(where + ".status is not a fit status");
  id.summary.status = *parsed;
  id.summary.output_written = *parsed == FitStatus::ok || *parsed == FitStatus::max_iterations;
  const Json& axes = field(j, "axes", where);
  id.uaj.axis = axis_from_json(field(axes, "uaj", "axes"), "axes.uaj");
  id.stj.axis = axis_from_json(field(axes, "stj", "axes"), "axes.stj");
  id.angle = number_from(field(j, "angle_deg", where), where + ".angle_deg") / kDegreesPerRadian;
  id.angle_sd = number_from(field(j, "angle_sd_deg", where), where) / kDegreesPerRadian;
  id.distance = number_from(field(j, "distance", where), where + ".distance");
  id.distance_sd = number_from(field(j, "distance_sd", where), where);
  id.neutral_marker = vector3_from(field(j, "neutral_marker", where), where + ".neutral_marker");
  const Json& rows = field(field(j, "dh", where), "rows", "dh");
  if (!rows.is_array() || rows.size() != 2) throw std::invalid_argument("dh.rows must hold 2 rows");
  for (std::size_t r = 0; r < 2; ++r) {
    const std::string w = "dh.rows[" + std::to_string(r) + "]";
    id.dh[r] = dh_from_json(rows[r], w);
    id.dh_sd[r] = dh_from_json(field(rows[r], "sd", w), w + ".sd");
  }
  const Json& obs = field(j, "observability", where);
  id.uaj.observability = observability_from_json(field(obs, "uaj", "observability"), "uaj");
  id.stj.observability = observability_from_json(field(obs, "stj", "observability"), "stj");
  return id;
}

void set_sole_frame_from_json(MeasuredPatientAxes& axes, const Json& frame_or_document) {
  const Json& frame = frame_or_document.is_object() && frame_or_document.contains("frame")
                          ? frame_or_document.at("frame")
                          : frame_or_document;
  axes.sole_T_input.reset();
  axes.landmarks.reset();
  axes.in_sole_frame = false;
  if (frame.is_object() && frame.contains("sole_T_input")) {
    axes.sole_T_input = matrix4_from(frame.at("sole_T_input"), "frame.sole_T_input");
  } else if (frame.is_object() && frame.contains("heel") && frame.contains("toe") &&
             frame.contains("medial")) {
    axes.landmarks = SoleLandmarks{vector3_from(frame.at("heel"), "frame.heel"),
                                   vector3_from(frame.at("toe"), "frame.toe"),
                                   vector3_from(frame.at("medial"), "frame.medial")};
  } else {
    throw std::invalid_argument("frame needs \"sole_T_input\" or \"heel\", \"toe\", \"medial\"");
  }
}

MeasuredPatientAxes patient_axes_from_json(const Json& j, LengthUnit default_unit) {
  if (!j.is_object() || !j.contains("axes") || !j.at("axes").is_object()) {
    throw std::invalid_argument("no \"axes\" object");
  }
  MeasuredPatientAxes m;
  m.axes = PatientAxes{axis_from_json(field(j.at("axes"), "uaj", "axes"), "axes.uaj"),
                       axis_from_json(field(j.at("axes"), "stj", "axes"), "axes.stj")};
  m.unit = default_unit;
  const auto unit_of = [&j](const char* key) -> std::optional<LengthUnit> {
    if (!j.contains(key)) return std::nullopt;
    const Json& u = j.at(key);
    const auto parsed =
        u.is_string() ? length_unit_from_string(u.get<std::string>()) : std::nullopt;
    // identify writes "length_unit": "input" when its files' unit is unknown.
    if (!parsed && !(std::string_view(key) == "length_unit" && u == "input")) {
      throw std::invalid_argument(std::string(key) + " must be \"mm\", \"m\" or \"in\"");
    }
    return parsed;
  };
  if (const auto u = unit_of("length_unit")) m.unit = *u;
  if (const auto u = unit_of("units")) m.unit = *u;
  if (j.contains("frame")) {
    set_sole_frame_from_json(m, j.at("frame"));
  } else {
    m.in_sole_frame = j.value("reference_frame", std::string()) == "sole";
  }
  return m;
}

Json design_check_to_json(const DesignCheck& c, const RobotGeometry& g,
                          const DesignCheckOptions& o) {
  const SeedDesignValues seed;
  const RobotMobility mob = robot_mobility();
  Json settings = Json::array();
  for (const SettingSingularity& s : c.settings) {
    settings.push_back({{"d1_m", s.d1},
                        {"d2_m", s.d2},
                        {"singular_inside_workspace", s.sign_change},
                        {"min_singular_value_m", s.min_sigma},
                        {"singular_theta_dp_deg_at_mid_theta_ie", s.crossing_theta_dp_deg}});
  }
  return {
      {"reading", to_string(g.stj_reading)},
      {"assumptions", design_assumptions(g)},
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
        {"at_a_omega_max", pose_to_json(c.at_a_omega_max)},
        {"a_omega_max_lowest_m", c.a_omega_max_lowest}}},
      {"constrained_mode",
       {{"min_actuator_force_N", c.constrained_min_actuator_force},  // null when infinite
        {"min_actuator_speed_mps", c.constrained_min_actuator_speed},
        {"min_singular_value_m", c.min_singular_value},
        {"singular_inside_workspace", c.singular_inside_workspace},
        {"at_min_singular_value", pose_to_json(c.at_min_singular_value)},
        {"grid_max_actuator_force_N", c.grid_max_actuator_force},
        {"neutral_actuator_force_N", c.neutral_actuator_force},
        {"settings", settings}}},
      {"seed",
       {{"leg_length_m", {seed.leg_length.lo, seed.leg_length.hi}},
        {"min_actuator_force_N", seed.min_actuator_force},
        {"min_actuator_speed_mps", seed.min_actuator_speed}}},
      {"notes", design_findings(c, o.requirements)},
  };
}

DesignCheck design_check_from_json(const Json& j) {
  const std::string w = "design";
  DesignCheck c;
  const Json& poses = field(field(j, "grid", w), "poses", "grid");
  if (!poses.is_number_integer()) throw std::invalid_argument("grid.poses must be an integer");
  c.poses = poses.get<int>();
  c.leg_length = interval_from(field(j, "leg_length_m", w), "leg_length_m");
  const Json& seed = field(j, "seed_mode", w);
  c.seed_min_actuator_force = number_from(field(seed, "min_actuator_force_N", "seed_mode"), w);
  c.seed_min_actuator_speed = number_from(field(seed, "min_actuator_speed_mps", "seed_mode"), w);
  c.a_omega_max = number_from(field(seed, "a_omega_max_m", "seed_mode"), w);
  c.at_a_omega_max = pose_from_json(field(seed, "at_a_omega_max", "seed_mode"), "at_a_omega_max");
  c.a_omega_max_lowest = number_from(field(seed, "a_omega_max_lowest_m", "seed_mode"), w);
  const Json& con = field(j, "constrained_mode", w);
  const std::string cw = "constrained_mode";
  // Written as null when infinite (singular inside the workspace).
  c.singular_inside_workspace =
      bool_from(field(con, "singular_inside_workspace", cw), cw + ".singular_inside_workspace");
  c.constrained_min_actuator_force = number_from(field(con, "min_actuator_force_N", cw), cw);
  if (std::isnan(c.constrained_min_actuator_force) && c.singular_inside_workspace) {
    c.constrained_min_actuator_force = std::numeric_limits<double>::infinity();
  }
  c.constrained_min_actuator_speed = number_from(field(con, "min_actuator_speed_mps", cw), cw);
  c.min_singular_value = number_from(field(con, "min_singular_value_m", cw), cw);
  c.at_min_singular_value =
      pose_from_json(field(con, "at_min_singular_value", cw), "at_min_singular_value");
  c.grid_max_actuator_force = number_from(field(con, "grid_max_actuator_force_N", cw), cw);
  c.neutral_actuator_force = number_from(field(con, "neutral_actuator_force_N", cw), cw);
  const Json& settings = field(con, "settings", cw);
  if (!settings.is_array()) throw std::invalid_argument("settings must be an array");
  for (const Json& s : settings) {
    SettingSingularity row;
    row.d1 = number_from(field(s, "d1_m", "settings"), "settings");
    row.d2 = number_from(field(s, "d2_m", "settings"), "settings");
    row.sign_change = bool_from(field(s, "singular_inside_workspace", "settings"), "settings");
    row.min_sigma = number_from(field(s, "min_singular_value_m", "settings"), "settings");
    const Eigen::VectorXd crossings = vector_from(
        field(s, "singular_theta_dp_deg_at_mid_theta_ie", "settings"), "settings crossings");
    row.crossing_theta_dp_deg.assign(crossings.data(), crossings.data() + crossings.size());
    c.settings.push_back(row);
  }
  return c;
}

Json tuning_to_json(const RobotTuning& t, const std::string& input, const RobotGeometry& g,
                    const PatientAxes& patient, const DesignCheckOptions& o) {
  Json out = {{"status", to_string(t.status)},
              {"message", t.message},
              {"input", input},
              {"frame", "sole frame: origin on the sole, x forward, y left, z up (m)"},
              {"patient_axes_sole",
               {{"uaj", axis_to_json(patient.uaj)}, {"stj", axis_to_json(patient.stj)}}},
              {"d1_m", t.d1},
              {"d2_m", t.d2},
              {"d1_exact_m", t.d1_exact},
              {"d2_exact_m", t.d2_exact},
              {"d1_range_m", {g.d1_range.lo, g.d1_range.hi}},
              {"d2_range_m", {g.d2_range.lo, g.d2_range.hi}}};
  if (t.output_written) {
    out["foot_rotation_deg"] = t.foot_rotation * kDegreesPerRadian;
    out["foot_offset_m"] = to_json_array(t.foot_offset);
    out["misalignment"] = {{"uaj", misalignment_to_json(t.uaj)},
                           {"stj", misalignment_to_json(t.stj)}};
    out["design"] = design_check_to_json(t.design, with_settings(g, t.d1, t.d2), o);
  }
  return out;
}

Json trajectory_summary_to_json(const RobotTrajectory& t) {
  return {{"status", to_string(t.status)},
          {"message", t.message},
          {"samples", t.samples.size()},
          {"peak_angular_velocity_rad_s", t.peak_angular_velocity},
          {"peak_leg_speed_mps", t.peak_leg_speed},
          {"peak_actuator_force_N", t.peak_actuator_force},
          {"crosses_singular_curve", t.crosses_singular_curve}};
}

}  // namespace arcid::interchange
