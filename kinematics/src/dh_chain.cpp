#include "arcid/kinematics/dh_chain.hpp"

#include <algorithm>
#include <cmath>

namespace arcid {

int dof(const DhChain& chain) {
  return static_cast<int>(
      std::count_if(chain.links.begin(), chain.links.end(),
                    [](const DhLink& l) { return l.joint != JointType::fixed; }));
}

Transform3 link_transform(const DhLink& link, DhConvention convention, double q) {
  DhParameters p = link.parameters;
  if (link.joint == JointType::revolute) p.theta += q;
  if (link.joint == JointType::prismatic) p.d += q;
  return convention == DhConvention::standard ? dh_standard(p) : dh_modified(p);
}

std::vector<Transform3> chain_frames(const DhChain& chain, const Eigen::VectorXd& q) {
  std::vector<Transform3> frames;
  frames.reserve(chain.links.size() + 1);
  frames.push_back(chain.base_T_first);
  Eigen::Index k = 0;
  for (const DhLink& link : chain.links) {
    const double qi = link.joint == JointType::fixed ? 0.0 : q(k++);
    frames.push_back(frames.back() * link_transform(link, chain.convention, qi));
  }
  return frames;
}

Transform3 forward_kinematics(const DhChain& chain, const Eigen::VectorXd& q) {
  return chain_frames(chain, q).back() * chain.last_T_tool;
}

DhChain standard_to_modified(const DhChain& chain) {
  DhChain out;
  out.convention = DhConvention::modified;
  out.base_T_first = chain.base_T_first;
  double previous_alpha = 0.0;
  double previous_a = 0.0;
  for (const DhLink& link : chain.links) {
    DhLink m = link;
    m.parameters.alpha = previous_alpha;
    m.parameters.a = previous_a;
    out.links.push_back(m);
    previous_alpha = link.parameters.alpha;
    previous_a = link.parameters.a;
  }
  out.last_T_tool =
      dh_standard(DhParameters{0.0, 0.0, previous_a, previous_alpha}) * chain.last_T_tool;
  return out;
}

DhRowsFromAxes dh_rows_from_axes(const DhFrame& first, std::span<const Axis3> axes,
                                 double parallel_tolerance) {
  DhRowsFromAxes out;
  out.frames.push_back(first);
  for (const Axis3& axis : axes) {
    const DhStep step = dh_from_lines(out.frames.back(), axis, parallel_tolerance);
    out.rows.push_back(step.parameters);
    out.frames.push_back(step.next);
    out.kinds.push_back(step.kind);
  }
  return out;
}

DhParameters dh_row_to_point(const DhFrame& frame, const Eigen::Vector3d& origin) {
  const Eigen::Vector3d z = frame.z.normalized();
  const Eigen::Vector3d w = origin - frame.origin;
  DhParameters p;
  p.d = z.dot(w);
  const Eigen::Vector3d radial = w - p.d * z;
  p.a = radial.norm();
  // Below this distance (relative to the coordinates' magnitude) the direction of `radial` is
  // rounding noise, so the current x is kept.
  const double scale = std::max({1.0, frame.origin.norm(), origin.norm()});
  const Eigen::Vector3d x = p.a > 1e-12 * scale ? Eigen::Vector3d(radial / p.a) : frame.x;
  p.theta = std::atan2(frame.x.cross(x).dot(z), frame.x.dot(x));
  p.alpha = 0.0;
  return p;
}

}  // namespace arcid
