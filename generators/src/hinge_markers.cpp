#include "arcid/generators/hinge_markers.hpp"

#include <algorithm>
#include <cmath>

namespace arcid::gen {

Eigen::Isometry3d rotation_about(const Axis3& line, double angle) {
  return Eigen::Translation3d(line.point) * Eigen::AngleAxisd(angle, line.direction.normalized()) *
         Eigen::Translation3d(-line.point);
}

namespace {
std::vector<std::string> names(const char* prefix, Eigen::Index n) {
  std::vector<std::string> out;
  for (Eigen::Index m = 0; m < n; ++m) out.push_back(prefix + std::to_string(m));
  return out;
}
}  // namespace

MarkerTrajectories distal_trajectories(const HingeScene& s,
                                       const std::vector<Eigen::Vector2d>& angles, bool two_axes) {
  std::vector<Eigen::Matrix3Xd> frames;
  for (std::size_t k = 0; k < angles.size(); ++k) {
    Eigen::Isometry3d T = rotation_about(s.axis, angles[k][0]);
    if (two_axes) T = T * rotation_about(s.second, angles[k][1]);
    frames.push_back(s.proximal_pose(static_cast<int>(k)) * T * s.distal_shape);
  }
  return make_marker_trajectories(names("D", s.distal_shape.cols()), frames, "mm");
}

MarkerTrajectories proximal_trajectories(const HingeScene& s, int frames) {
  std::vector<Eigen::Matrix3Xd> out;
  for (int k = 0; k < frames; ++k) out.push_back(s.proximal_pose(k) * s.proximal_shape);
  return make_marker_trajectories(names("P", s.proximal_shape.cols()), out, "mm");
}

std::vector<Eigen::Vector2d> arc_angles(double from, double to, int n) {
  std::vector<Eigen::Vector2d> a;
  for (int k = 0; k < n; ++k) a.emplace_back(from + (to - from) * k / std::max(1, n - 1), 0.0);
  return a;
}

HingeScene ankle_scene() {
  HingeScene s;
  s.axis = {Eigen::Vector3d(120.0, -80.0, 310.0), Eigen::Vector3d(0.3, -0.9, 0.2).normalized()};
  s.second = {Eigen::Vector3d(135.0, -60.0, 280.0), Eigen::Vector3d(0.8, 0.1, 0.55).normalized()};
  s.distal_shape.resize(3, 4);
  s.distal_shape << 200, 230, 215, 205,  //
      -40, -35, -10, -50,                //
      250, 262, 245, 230;
  s.proximal_shape.resize(3, 4);
  s.proximal_shape << 100, 140, 120, 110,  //
      -90, -85, -60, -100,                 //
      420, 430, 460, 400;
  return s;
}

void move_proximal(HingeScene& s) {
  s.proximal_pose = [](int k) {
    const double t = 0.37 * k;
    return Eigen::Isometry3d(
        Eigen::Translation3d(30.0 + 10.0 * std::sin(t), -0.5 * t, 12.0 * std::cos(1.3 * t)) *
        Eigen::AngleAxisd(0.14 * std::sin(0.8 * t) + 0.3,
                          Eigen::Vector3d(0.2, 0.5, -1.0).normalized()));
  };
}

Axis3 lab_axis(const HingeScene& s, const Axis3& line) {
  const Eigen::Isometry3d P = s.proximal_pose(0);
  return {P * line.point, P.linear() * line.direction};
}

}  // namespace arcid::gen
