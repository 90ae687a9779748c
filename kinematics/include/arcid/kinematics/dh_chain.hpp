// Serial chains described by Denavit-Hartenberg rows, and their forward kinematics.
//
// Conventions (see also arcid/core/lines.hpp and transform.hpp):
//  - standard (distal) D-H, the default: link i maps frame i into frame i−1 as
//      (i−1)_T_i = Rz(θ_i)·Tz(d_i)·Tx(a_i)·Rx(α_i)            (KDL Frame::DH, Spong)
//    z_{i−1} is the axis of joint i; the joint variable adds to θ_i (revolute) or d_i (prismatic);
//  - modified (proximal, Craig 1989) D-H, an option:
//      (i−1)_T_i = Rx(α_{i−1})·Tx(a_{i−1})·Rz(θ_i)·Tz(d_i)    (KDL Frame::DH_Craig1989)
//    here each row stores (α_{i−1}, a_{i−1}, θ_i, d_i) in the DhParameters fields of the same name.
// The chain maps tool coordinates into base coordinates:
//      base_T_tool(q) = base_T_first · Π_i (i−1)_T_i(q_i) · last_T_tool
// Angles in radians, lengths in the unit of the rows (the ankle model uses mm, the robot m).
// Frame-explicit names: a_T_b maps coordinates in frame b into frame a.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "arcid/core/lines.hpp"
#include "arcid/core/types.hpp"
#include "arcid/kinematics/transform.hpp"

namespace arcid {

enum class DhConvention { standard, modified };

enum class JointType {
  revolute,   // the joint variable is added to θ (radians)
  prismatic,  // the joint variable is added to d (length unit)
  fixed,      // no variable: a constant transform written as a D-H row
};

// One row. `parameters` holds the constant part: for a revolute joint θ is the joint offset
// (the value of θ when the joint variable is 0, the seed's θ°).
struct DhLink {
  DhParameters parameters;
  JointType joint = JointType::revolute;
};

struct DhChain {
  std::vector<DhLink> links;
  DhConvention convention = DhConvention::standard;
  Transform3 base_T_first = Transform3::Identity();  // places frame 0 in the base frame
  Transform3 last_T_tool = Transform3::Identity();   // places the tool in the last D-H frame
};

// Number of movable (non-fixed) joints: the size of q.
int dof(const DhChain& chain);

// (i−1)_T_i for one row with joint variable q (ignored for fixed rows).
Transform3 link_transform(const DhLink& link, DhConvention convention, double q);

// base_T_tool(q). Precondition: q.size() == dof(chain); q lists the movable joints in order.
Transform3 forward_kinematics(const DhChain& chain, const Eigen::VectorXd& q);

// base_T_i for i = 0..links.size() (index 0 is base_T_first; the tool is not included).
std::vector<Transform3> chain_frames(const DhChain& chain, const Eigen::VectorXd& q);

// The same geometry written in the modified convention: row i takes (α, a) of standard row i−1
// (zero for the first row) and (θ, d) of standard row i; the last standard (a, α) move into
// last_T_tool. Forward kinematics are equal for every q; the intermediate frames differ (a
// modified frame i sits on joint axis i, a standard frame i on axis i+1). Standard input only.
DhChain standard_to_modified(const DhChain& chain);

// Standard D-H rows through a sequence of joint axes (each axis' direction sign is kept as z).
// Starts from `first` (frame 0, whose z is the first joint axis) and applies dh_from_lines to each
// next axis; `frames` are the D-H frames 0..n in the coordinates of `first`'s parent frame.
struct DhRowsFromAxes {
  std::vector<DhParameters> rows;  // rows[i] maps frame i+1 into frame i
  std::vector<DhFrame> frames;     // frames[0] == first
  std::vector<LinePairKind> kinds;
};
DhRowsFromAxes dh_rows_from_axes(const DhFrame& first, std::span<const Axis3> axes,
                                 double parallel_tolerance = 1e-12);

// The standard D-H row from `frame` to a frame whose origin is `origin` and whose z is parallel
// to frame.z (α = 0): d is the offset of `origin` along z, x points from the axis to `origin`
// (a = its distance). Used for a tool frame on a given point. If `origin` lies on the axis
// (a = 0) x is kept.
DhParameters dh_row_to_point(const DhFrame& frame, const Eigen::Vector3d& origin);

}  // namespace arcid
