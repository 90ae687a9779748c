#include "arcid/kinematics/rotation.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace arcid {

Eigen::Matrix3d rotation_from_rpy(const RollPitchYaw& rpy) {
  return (Eigen::AngleAxisd(rpy.yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

RollPitchYaw roll_pitch_yaw(const Eigen::Matrix3d& R) {
  // R(2,0) = −sin β and hypot(R(0,0), R(1,0)) = cos β ≥ 0: atan2 of both keeps full accuracy near
  // ±π/2, where asin(−R(2,0)) would lose half the digits.
  const double cos_pitch = std::hypot(R(0, 0), R(1, 0));
  RollPitchYaw rpy;
  rpy.pitch = std::atan2(-R(2, 0), cos_pitch);
  // Below this cos β the roll and yaw columns are rounding noise (machine epsilon scale).
  constexpr double kGimbalLock = 1e-12;
  if (cos_pitch > kGimbalLock) {
    rpy.roll = std::atan2(R(2, 1), R(2, 2));
    rpy.yaw = std::atan2(R(1, 0), R(0, 0));
  } else {
    // With roll = 0: R(0,1) = −sin γ and R(1,1) = cos γ.
    rpy.roll = 0.0;
    rpy.yaw = std::atan2(-R(0, 1), R(1, 1));
  }
  return rpy;
}

}  // namespace arcid
