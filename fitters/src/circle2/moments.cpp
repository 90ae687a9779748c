#include "arcid/fitters/circle2/moments.hpp"

namespace arcid {

CircleMoments compute_circle_moments(Points2 points, const Normalization2& normalization) {
  CircleMoments m;
  m.n = points.cols();
  const double inv_scale = 1.0 / normalization.scale;
  double suu = 0, suv = 0, svv = 0, suz = 0, svz = 0, szz = 0;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const double u = (points(0, i) - normalization.centroid.x()) * inv_scale;
    const double v = (points(1, i) - normalization.centroid.y()) * inv_scale;
    const double z = u * u + v * v;
    suu += u * u;
    suv += u * v;
    svv += v * v;
    suz += u * z;
    svz += v * z;
    szz += z * z;
  }
  const double inv_n = 1.0 / static_cast<double>(m.n);
  m.Muu = suu * inv_n;
  m.Muv = suv * inv_n;
  m.Mvv = svv * inv_n;
  m.Muz = suz * inv_n;
  m.Mvz = svz * inv_n;
  m.Mzz = szz * inv_n;
  m.Mz = m.Muu + m.Mvv;
  return m;
}

}  // namespace arcid
