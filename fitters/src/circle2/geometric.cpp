#include "geometric.hpp"

#include <cmath>

#include "arcid/fitters/circle2/moments.hpp"
#include "arcid/fitters/circle2/run_fit.hpp"

namespace arcid::detail {

GeometricPass geometric_pass(Points2 points, const Normalization2& normalization,
                             const Eigen::Vector3d& abR) {
  const double inv_scale = 1.0 / normalization.scale;
  const double a = abR[0], b = abR[1], R = abR[2];
  double su = 0, sv = 0, suu = 0, suv = 0, svv = 0, sg = 0, sug = 0, svg = 0, sgg = 0;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const double du = (points(0, i) - normalization.centroid.x()) * inv_scale - a;
    const double dv = (points(1, i) - normalization.centroid.y()) * inv_scale - b;
    const double r = std::sqrt(du * du + dv * dv);  // no overflow: |du|, |dv| ≲ 1e12
    const double g = r - R;
    const double u = r > 0.0 ? du / r : 0.0;
    const double v = r > 0.0 ? dv / r : 0.0;
    su += u;
    sv += v;
    suu += u * u;
    suv += u * v;
    svv += v * v;
    sg += g;
    sug += u * g;
    svg += v * g;
    sgg += g * g;
  }
  const double inv_n = 1.0 / static_cast<double>(points.cols());
  GeometricPass pass;
  pass.cost = sgg;
  pass.jtj << suu, suv, su,  //
      suv, svv, sv,          //
      su, sv, points.cols();
  pass.jtj *= inv_n;
  pass.jtg = -inv_n * Eigen::Vector3d(sug, svg, sg);
  return pass;
}

bool runaway_circle(const Eigen::Vector3d& abR) {
  return !plausible_normalized_circle(Circle2{abR.head<2>(), abR[2]});
}

TlsLine best_line(Points2 points, const Normalization2& normalization) {
  const CircleMoments m = compute_circle_moments(points, normalization);
  // Smallest eigenvalue of the 2×2 scatter [[Muu, Muv], [Muv, Mvv]] (mean squared distance to
  // the TLS line), as det/λ_max to avoid cancelling the large eigenvalue against the trace.
  const double half_trace = 0.5 * (m.Muu + m.Mvv);
  const double lambda_max =
      half_trace + std::sqrt(0.25 * (m.Muu - m.Mvv) * (m.Muu - m.Mvv) + m.Muv * m.Muv);
  const double lambda_min = (m.Muu * m.Mvv - m.Muv * m.Muv) / lambda_max;
  TlsLine line;
  line.cost = static_cast<double>(m.n) * lambda_min;
  // (S − λ_max I)·n = 0 for the normal n of λ_min's eigenvector ⊥ λ_max's: take the larger of
  // the two rows of S − λ_max I (both vanish only for an isotropic scatter, where any normal is
  // a TLS normal and the default stays).
  const Eigen::Vector2d row0(m.Muu - lambda_max, m.Muv), row1(m.Muv, m.Mvv - lambda_max);
  const Eigen::Vector2d& row = row0.squaredNorm() >= row1.squaredNorm() ? row0 : row1;
  if (row.squaredNorm() > 0.0) line.normal = row.normalized();
  return line;
}

bool no_better_than_line(Points2 points, const Normalization2& normalization, double cost) {
  return !(cost < best_line(points, normalization).cost);
}

}  // namespace arcid::detail
