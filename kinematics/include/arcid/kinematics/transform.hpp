// Rigid transforms for the kinematics module. Frame-explicit names: `a_T_b` maps coordinates in
// frame b into frame a, so a_T_b * b_T_c == a_T_c. Right-handed frames; angles in radians;
// lengths in the unit of the inputs (the ankle model uses millimetres, the robot metres).
#pragma once

#include <Eigen/Geometry>

#include "arcid/core/lines.hpp"
#include "arcid/core/types.hpp"

namespace arcid {

using Transform3 = Eigen::Isometry3d;

// Rotation by `angle` about the line (right-hand rule about line.direction), as a rigid motion.
Transform3 rotation_about_line(const Axis3& line, double angle);

// Standard D-H link transform A = Rz(θ)·Tz(d)·Tx(a)·Rx(α) (KDL Frame::DH).
Transform3 dh_standard(const DhParameters& p);

// Modified (proximal, Craig 1989) D-H link transform A = Rx(α)·Tx(a)·Rz(θ)·Tz(d)
// (KDL Frame::DH_Craig1989), with α, a belonging to the previous link.
Transform3 dh_modified(const DhParameters& p);

// The D-H frame (origin, x, z) as a transform world_T_frame.
Transform3 to_transform(const DhFrame& frame);

}  // namespace arcid
