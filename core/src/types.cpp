#include "arcid/core/types.hpp"

namespace arcid {

Plane3 canonical_plane(const Eigen::Vector3d& normal, double offset) {
  const double norm = normal.norm();
  Eigen::Vector3d n = normal / norm;
  double d = offset / norm;
  Eigen::Index largest = 0;
  n.cwiseAbs().maxCoeff(&largest);
  const bool flip = (d < 0.0) || (d == 0.0 && n[largest] < 0.0);
  if (flip) {
    n = -n;
    d = -d;
  }
  return {n, d};
}

}  // namespace arcid
