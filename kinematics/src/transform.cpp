#include "arcid/kinematics/transform.hpp"

namespace arcid {

Transform3 rotation_about_line(const Axis3& line, double angle) {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(angle, line.direction.normalized()).toRotationMatrix();
  Transform3 T = Transform3::Identity();
  T.linear() = R;
  T.translation() = line.point - R * line.point;
  return T;
}

Transform3 dh_standard(const DhParameters& p) {
  Transform3 T = Transform3::Identity();
  T.rotate(Eigen::AngleAxisd(p.theta, Eigen::Vector3d::UnitZ()));
  T.translate(Eigen::Vector3d(0, 0, p.d));
  T.translate(Eigen::Vector3d(p.a, 0, 0));
  T.rotate(Eigen::AngleAxisd(p.alpha, Eigen::Vector3d::UnitX()));
  return T;
}

Transform3 dh_modified(const DhParameters& p) {
  Transform3 T = Transform3::Identity();
  T.rotate(Eigen::AngleAxisd(p.alpha, Eigen::Vector3d::UnitX()));
  T.translate(Eigen::Vector3d(p.a, 0, 0));
  T.rotate(Eigen::AngleAxisd(p.theta, Eigen::Vector3d::UnitZ()));
  T.translate(Eigen::Vector3d(0, 0, p.d));
  return T;
}

Transform3 to_transform(const DhFrame& frame) {
  Transform3 T = Transform3::Identity();
  T.linear().col(0) = frame.x;
  T.linear().col(1) = frame.z.cross(frame.x);
  T.linear().col(2) = frame.z;
  T.translation() = frame.origin;
  return T;
}

}  // namespace arcid
