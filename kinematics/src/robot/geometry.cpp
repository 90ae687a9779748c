#include "arcid/kinematics/robot/geometry.hpp"
#include "arcid/core/units.hpp"

#include <cmath>
#include <numbers>

namespace arcid {

namespace {}  // namespace

std::string_view to_string(StjReading reading) {
  switch (reading) {
    case StjReading::literal:
      return "L";
    case StjReading::elevation:
      return "S";
    case StjReading::projections:
      return "P";
  }
  return "?";
}

std::optional<StjReading> stj_reading_from_string(std::string_view text) {
  if (text == "L" || text == "literal") return StjReading::literal;
  if (text == "S" || text == "elevation") return StjReading::elevation;
  if (text == "P" || text == "projections") return StjReading::projections;
  return std::nullopt;
}

Eigen::Vector3d stj_direction(StjReading reading, double deg_xz, double deg_xy) {
  const double xz = deg_xz * kRadiansPerDegree;  // the y component's angle
  const double xy = deg_xy * kRadiansPerDegree;  // the z component's angle
  switch (reading) {
    case StjReading::literal: {
      // Angle with a plane = asin of the component along its normal.
      const double y = std::sin(xz), z = std::sin(xy);
      return {std::sqrt(1.0 - y * y - z * z), y, z};
    }
    case StjReading::elevation:
      return {std::cos(xy) * std::cos(xz), std::cos(xy) * std::sin(xz), std::sin(xy)};
    case StjReading::projections:
      return Eigen::Vector3d(1.0, std::tan(xz), std::tan(xy)).normalized();
  }
  return Eigen::Vector3d::Constant(kNaN);
}

RobotGeometry seed_robot_geometry() { return RobotGeometry{}; }

RobotGeometry with_settings(RobotGeometry geometry, double d1, double d2) {
  geometry.d1 = d1;
  geometry.d2 = d2;
  return geometry;
}

Axis3 uaj_axis(const RobotGeometry& g) {
  const double sign = g.dorsiflexion_positive ? -1.0 : 1.0;
  return Axis3{Eigen::Vector3d(0, 0, g.strut_height), Eigen::Vector3d(0, sign, 0)};
}

Eigen::Vector3d platform_origin_neutral(const RobotGeometry& g) {
  return {g.platform_origin_x, 0.0, g.strut_height - g.d2};
}

Axis3 stj_axis_neutral(const RobotGeometry& g) {
  const Eigen::Vector3d heel(-g.d1, g.heel_point_y, g.strut_height - g.d2 + g.heel_point_height);
  const Eigen::Vector3d u_s = stj_direction(g.stj_reading, g.stj_angle_xz_deg, g.stj_angle_xy_deg);
  return Axis3{heel, g.eversion_positive ? Eigen::Vector3d(-u_s) : u_s};
}

Eigen::Vector3d platform_point(const RobotGeometry& g, int leg) {
  const Eigen::Vector2d& a = g.platform_points[static_cast<std::size_t>(leg)];
  return {a.x(), a.y(), g.platform_point_height};
}

int grubler_mobility(int bodies, int joints, int joint_freedoms) {
  return 6 * (bodies - joints - 1) + joint_freedoms;
}

RobotMobility robot_mobility() {
  RobotMobility m;
  m.mobility = grubler_mobility(m.bodies, m.joints, m.joint_freedoms);
  m.seed_mobility = grubler_mobility(m.seed_bodies, m.seed_joints, m.joint_freedoms);
  m.free_slide_mobility = grubler_mobility(m.bodies, m.joints, m.joint_freedoms + 1);
  return m;
}

}  // namespace arcid
