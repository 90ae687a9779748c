// Roll, pitch and yaw of a rotation matrix in the convention the seed's Table 2 uses
// (docs/kinematics.md §1.2): R = Rz(yaw)·Ry(pitch)·Rx(roll), i.e. intrinsic z-y'-x'' (= extrinsic
// x-y-z, Corke's tr2rpy/rpy2r). Angles in radians. Ranges: roll, yaw ∈ (−π, π],
// pitch ∈ [−π/2, π/2].
#pragma once

#include <Eigen/Core>

namespace arcid {

struct RollPitchYaw {
  double roll = 0.0;   // α, about x
  double pitch = 0.0;  // β, about y
  double yaw = 0.0;    // γ, about z
};

// R = Rz(yaw)·Ry(pitch)·Rx(roll).
Eigen::Matrix3d rotation_from_rpy(const RollPitchYaw& rpy);

// The inverse of rotation_from_rpy for a proper rotation. At gimbal lock (|pitch| = π/2, where
// only yaw − roll or yaw + roll is defined) roll is set to 0 and yaw carries the whole rotation
// about z.
RollPitchYaw roll_pitch_yaw(const Eigen::Matrix3d& rotation);

}  // namespace arcid
