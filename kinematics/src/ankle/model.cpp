#include "arcid/kinematics/ankle/model.hpp"
#include "arcid/core/units.hpp"

#include <cmath>
#include <numbers>

namespace arcid {
namespace {

// The knee frame as D-H frame 0: its z (the knee axis) is the first, fixed, "joint" axis.
const DhFrame kKneeFrame{Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(),
                         Eigen::Vector3d::UnitZ()};

// The right-foot chain built from the axis lines (docs/kinematics.md §1.4): the knee row to the
// UAJ, the UAJ row to the STJ, the STJ row to the D-H foot frame at P_f (α = 0), and a tool
// transform to the foot frame (origin P_f, parallel to the shank frame at standing).
DhChain right_chain(const AnkleParameters& p) {
  const Eigen::Vector3d pf(p.shank_length, 0.0, 0.0);
  const std::array<Axis3, 2> axes{Axis3{pf + p.uaj_point_from_pf, p.uaj_direction.normalized()},
                                  Axis3{pf + p.stj_point_from_pf, p.stj_direction.normalized()}};
  const DhRowsFromAxes rows = dh_rows_from_axes(kKneeFrame, axes);
  DhChain chain;
  chain.links = {DhLink{rows.rows[0], JointType::fixed}, DhLink{rows.rows[1], JointType::revolute},
                 DhLink{dh_row_to_point(rows.frames[2], pf), JointType::revolute}};
  const Transform3 shank_T_dh_foot = forward_kinematics(chain, Eigen::Vector2d::Zero());
  Transform3 shank_T_foot = Transform3::Identity();
  shank_T_foot.translation() = pf;
  chain.last_T_tool = shank_T_dh_foot.inverse() * shank_T_foot;
  return chain;
}

// Mirror image z → −z of a standard chain whose base frame is the shank frame: frames map to
// M·frame·M (M = diag(1, 1, −1), proper rotations again), so each row becomes (θ, −d, a, −α).
DhChain mirrored(DhChain chain) {
  for (DhLink& link : chain.links) {
    link.parameters.d = -link.parameters.d;
    link.parameters.alpha = -link.parameters.alpha;
  }
  const Eigen::Matrix3d M = sagittal_mirror();
  Transform3 tool = Transform3::Identity();
  tool.linear() = M * chain.last_T_tool.linear() * M;
  tool.translation() = M * chain.last_T_tool.translation();
  chain.last_T_tool = tool;
  return chain;
}

Eigen::VectorXd joint_vector(const AnkleAngles& a) {
  return Eigen::Vector2d(a.dp_deg * kRadiansPerDegree, a.ie_deg * kRadiansPerDegree);
}

}  // namespace

AnkleParameters AnkleParameters::dul_johnson() {
  AnkleParameters p;
  // docs/kinematics.md §1.2 [DER]: unit directions in the knee frame; the + sign of u2 makes
  // +θie eversion.
  p.uaj_direction = Eigen::Vector3d(0.12789, 0.60542, -0.78556).normalized();
  p.stj_direction = Eigen::Vector3d(0.35593, 0.92427, 0.13796).normalized();
  // docs/kinematics.md §1.3 [DER]: the UAJ 57.6 mm above and 12 mm behind P_f, the STJ near
  // P_f.
  p.uaj_point_from_pf = Eigen::Vector3d(-57.6, 12.0, -0.1);
  p.stj_point_from_pf = Eigen::Vector3d(-1.9, 1.7, -6.8);
  return p;
}

Eigen::Matrix3d sagittal_mirror() { return Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal(); }

AnkleModel::AnkleModel(const AnkleParameters& parameters)
    : parameters_(parameters), chain_(right_chain(parameters)) {
  if (parameters_.side == FootSide::left) chain_ = mirrored(chain_);
}

Transform3 AnkleModel::shank_T_foot(const AnkleAngles& angles) const {
  return forward_kinematics(chain_, joint_vector(angles));
}

Transform3 AnkleModel::shank_T_talus(double dp_deg) const {
  return chain_frames(chain_, joint_vector(AnkleAngles{dp_deg, 0.0}))[2];
}

Eigen::Vector3d AnkleModel::p_f(const AnkleAngles& angles) const {
  return shank_T_foot(angles).translation();
}

Eigen::Vector3d AnkleModel::marker_in_foot() const {
  return parameters_.side == FootSide::left
             ? Eigen::Vector3d(sagittal_mirror() * parameters_.marker_from_pf)
             : parameters_.marker_from_pf;
}

Eigen::Vector3d AnkleModel::marker(const AnkleAngles& angles) const {
  return shank_T_foot(angles) * marker_in_foot();
}

Axis3 AnkleModel::uaj() const {
  const Transform3 shank_T_uaj = chain_frames(chain_, Eigen::Vector2d::Zero())[1];
  return Axis3{shank_T_uaj.translation(), shank_T_uaj.linear().col(2)};
}

Axis3 AnkleModel::stj(double dp_deg) const {
  const Transform3 shank_T_talus_frame = shank_T_talus(dp_deg);
  return Axis3{shank_T_talus_frame.translation(), shank_T_talus_frame.linear().col(2)};
}

DhParameters AnkleModel::uaj_to_stj(double dp_deg) const {
  DhParameters row = chain_.links[1].parameters;
  row.theta += dp_deg * kRadiansPerDegree;
  return row;
}

double AnkleModel::knee_uaj_angle_deg() const {
  return angle_between_lines(Eigen::Vector3d::UnitZ(), uaj().direction) / kRadiansPerDegree;
}

double AnkleModel::uaj_stj_angle_deg() const {
  return angle_between_lines(uaj().direction, stj(0.0).direction) / kRadiansPerDegree;
}

RollPitchYaw AnkleModel::foot_rpy_deg(const AnkleAngles& angles) const {
  const RollPitchYaw rad = roll_pitch_yaw(shank_T_foot(angles).linear());
  return RollPitchYaw{rad.roll / kRadiansPerDegree, rad.pitch / kRadiansPerDegree,
                      rad.yaw / kRadiansPerDegree};
}

}  // namespace arcid
