#include "arcid/kinematics/robot/tuning.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "arcid/core/lines.hpp"
#include "arcid/kinematics/transform.hpp"

namespace arcid {

namespace {

// Directions this close to a plane (sine of the angle) give no usable crossing point: a 1e-6
// tilt already puts the crossing kilometres away for axis points a few cm from the plane.
constexpr double kCrossingTolerance = 1e-6;

Axis3 normalized(const Axis3& a) { return Axis3{a.point, a.direction.normalized()}; }

bool finite(const Axis3& a) {
  return a.point.allFinite() && a.direction.allFinite() && a.direction.norm() > 0.0;
}

// Distance of point p from the line.
double distance_to_line(const Axis3& line, const Eigen::Vector3d& p) {
  const Eigen::Vector3d w = p - line.point;
  return (w - line.direction * line.direction.dot(w)).norm();
}

AxisMisalignment misalignment(const Axis3& robot, const Axis3& patient, const Eigen::Vector3d& at,
                              double half_length) {
  AxisMisalignment m;
  const CommonNormal cn = common_normal(robot, patient);
  m.angle = std::min(cn.angle, std::numbers::pi - cn.angle);
  m.distance = cn.distance;
  // The distance to a line is convex along another line: its max over a segment is at an end.
  m.max_distance = std::max(distance_to_line(robot, at + half_length * patient.direction),
                            distance_to_line(robot, at - half_length * patient.direction));
  return m;
}

}  // namespace

std::string_view to_string(TuningStatus status) {
  switch (status) {
    case TuningStatus::ok:
      return "ok";
    case TuningStatus::clamped:
      return "clamped";
    case TuningStatus::out_of_range:
      return "out_of_range";
    case TuningStatus::degenerate_axes:
      return "degenerate_axes";
    case TuningStatus::non_finite_input:
      return "non_finite_input";
    case TuningStatus::not_run:
      return "not_run";
  }
  return "unknown";
}

std::optional<Transform3> sole_frame_from_landmarks(const Eigen::Vector3d& heel,
                                                    const Eigen::Vector3d& toe,
                                                    const Eigen::Vector3d& medial) {
  if (!heel.allFinite() || !toe.allFinite() || !medial.allFinite()) return std::nullopt;
  const Eigen::Vector3d forward = toe - heel;
  const Eigen::Vector3d side = medial - heel;
  // Relative to the landmarks' spread: below 1e-9 the frame's axes are rounding noise.
  const double scale = std::max(forward.norm(), side.norm());
  if (!(scale > 0.0) || forward.cross(side).norm() <= 1e-9 * scale * scale) return std::nullopt;
  Eigen::Matrix3d input_R_sole;
  input_R_sole.col(0) = forward.normalized();
  input_R_sole.col(1) = (side - input_R_sole.col(0) * input_R_sole.col(0).dot(side)).normalized();
  input_R_sole.col(2) = input_R_sole.col(0).cross(input_R_sole.col(1));
  Transform3 sole_T_input = Transform3::Identity();
  sole_T_input.linear() = input_R_sole.transpose();
  sole_T_input.translation() = -(input_R_sole.transpose() * heel);
  return sole_T_input;
}

PatientAxes patient_axes_from_ankle_model(const AnkleModel& model) {
  Eigen::Matrix3d sole_R_shank;
  sole_R_shank << 0, -1, 0, 0, 0, 1, -1, 0, 0;
  const Eigen::Vector3d p_f = model.p_f(AnkleAngles{});
  // Mirror a left foot back onto the right-foot robot (y → −y in the sole frame).
  const Eigen::Vector3d side(1.0, model.side() == FootSide::left ? -1.0 : 1.0, 1.0);
  const auto to_sole = [&](const Axis3& a) {
    return Axis3{side.cwiseProduct(sole_R_shank * (a.point - p_f)) / 1000.0,
                 side.cwiseProduct(sole_R_shank * a.direction)};
  };
  return PatientAxes{to_sole(model.uaj()), to_sole(model.stj(0.0))};
}

PatientAxes robot_axes_in_platform(const RobotGeometry& g) {
  const Eigen::Vector3d origin = platform_origin_neutral(g);
  const Axis3 uaj = uaj_axis(g);
  const Axis3 stj = stj_axis_neutral(g);
  return PatientAxes{Axis3{uaj.point - origin, uaj.direction},
                     Axis3{stj.point - origin, stj.direction}};
}

RobotTuning tune_robot(const RobotGeometry& g, const PatientAxes& patient, const TuningOptions& o) {
  RobotTuning t;
  if (!finite(patient.uaj) || !finite(patient.stj)) {
    t.status = TuningStatus::non_finite_input;
    t.message = "patient axis not finite or with a zero direction";
    return t;
  }
  Axis3 uaj = normalized(patient.uaj);
  Axis3 stj = normalized(patient.stj);
  if (std::abs(uaj.direction.y()) < kCrossingTolerance ||
      uaj.direction.head<2>().norm() < kCrossingTolerance) {
    t.status = TuningStatus::degenerate_axes;
    t.message = "UAJ vertical or parallel to the midsagittal plane";
    return t;
  }
  // The malleolar midpoint: the UAJ on the midsagittal plane y = 0.
  const Eigen::Vector3d malleolar = uaj.point - uaj.direction * (uaj.point.y() / uaj.direction.y());
  t.foot_rotation = 0.0;
  if (o.rotate_foot_to_uaj) {
    // Turn about the vertical through the malleolar point until the UAJ's horizontal projection
    // lies along ±y (the nearer of the two: axis signs are arbitrary).
    t.foot_rotation = std::remainder(
        std::numbers::pi / 2 - std::atan2(uaj.direction.y(), uaj.direction.x()), std::numbers::pi);
    const Transform3 turn =
        rotation_about_line(Axis3{malleolar, Eigen::Vector3d::UnitZ()}, t.foot_rotation);
    uaj = Axis3{turn * uaj.point, turn.linear() * uaj.direction};
    stj = Axis3{turn * stj.point, turn.linear() * stj.direction};
  }
  if (std::abs(stj.direction.z()) < kCrossingTolerance) {
    t.status = TuningStatus::degenerate_axes;
    t.message = "STJ parallel to the sole";
    return t;
  }
  // The heel point: the STJ on the plane z = heel_point_height.
  const Eigen::Vector3d heel =
      stj.point - stj.direction * ((stj.point.z() - g.heel_point_height) / stj.direction.z());
  // Signed horizontal distance of the heel point from the projected UAJ, posterior positive.
  const Eigen::Vector2d along = uaj.direction.head<2>().normalized();
  Eigen::Vector2d posterior(along.y(), -along.x());
  if (posterior.x() > 0.0) posterior = -posterior;
  t.d1_exact = posterior.dot((heel - malleolar).head<2>());
  t.d2_exact = malleolar.z();
  t.d1 = o.clamp_to_ranges ? std::clamp(t.d1_exact, g.d1_range.lo, g.d1_range.hi) : t.d1_exact;
  t.d2 = o.clamp_to_ranges ? std::clamp(t.d2_exact, g.d2_range.lo, g.d2_range.hi) : t.d2_exact;
  const bool out = !g.d1_range.contains(t.d1_exact) || !g.d2_range.contains(t.d2_exact);
  t.output_written = true;
  if (!out) {
    t.status = TuningStatus::ok;
    t.message = "settings inside the adjustable ranges";
  } else if (o.clamp_to_ranges) {
    t.status = TuningStatus::clamped;
    t.message = "a setting was outside its adjustable range and was clamped";
  } else {
    t.status = TuningStatus::out_of_range;
    t.message = "a setting lies outside its adjustable range (kept as computed: clamping is off)";
  }

  const RobotGeometry tuned = with_settings(g, t.d1, t.d2);
  const PatientAxes robot = robot_axes_in_platform(tuned);
  // Slide the foot along x_p so that the malleolar point sits on the robot's UAJ (at y = 0).
  t.foot_offset = Eigen::Vector3d(robot.uaj.point.x() - malleolar.x(), 0.0, 0.0);
  t.patient_in_platform = PatientAxes{Axis3{uaj.point + t.foot_offset, uaj.direction},
                                      Axis3{stj.point + t.foot_offset, stj.direction}};
  t.uaj = misalignment(robot.uaj, t.patient_in_platform.uaj, malleolar + t.foot_offset,
                       o.misalignment_half_length);
  t.stj = misalignment(robot.stj, t.patient_in_platform.stj, heel + t.foot_offset,
                       o.misalignment_half_length);
  DesignCheckOptions design = o.design;
  design.d1_values = {t.d1};
  design.d2_values = {t.d2};
  t.design = run_design_check(tuned, design);
  return t;
}

}  // namespace arcid
