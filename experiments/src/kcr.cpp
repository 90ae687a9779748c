#include "arcid/experiments/kcr.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace arcid::exp {

Eigen::Matrix3d kcr_circle2(const Circle2& truth, const Eigen::Matrix2Xd& true_points,
                            double sigma) {
  Eigen::Matrix3d WtW = Eigen::Matrix3d::Zero();
  for (Eigen::Index i = 0; i < true_points.cols(); ++i) {
    const Eigen::Vector2d r = (true_points.col(i) - truth.center).normalized();
    const Eigen::Vector3d w(r.x(), r.y(), 1.0);
    WtW += w * w.transpose();
  }
  return sigma * sigma * WtW.inverse();
}

Eigen::Matrix3d kcr_circle2_uniform_arc(double half_angle, int n, double sigma) {
  const double a = half_angle;
  const double c1 = std::sin(a) / a;
  const double c2 = 0.5 * (1.0 + std::sin(2.0 * a) / (2.0 * a));
  const double s2 = 0.5 * (1.0 - std::sin(2.0 * a) / (2.0 * a));
  const double scale = sigma * sigma / n;
  const double det = c2 - c1 * c1;
  Eigen::Matrix3d K = Eigen::Matrix3d::Zero();
  K(0, 0) = scale / det;
  K(1, 1) = scale / s2;
  K(2, 2) = scale * c2 / det;
  K(0, 2) = K(2, 0) = -scale * c1 / det;
  return K;
}

Circle3Frame circle3_frame(const Circle3& truth) {
  Circle3Frame f;
  f.n = truth.normal.normalized();
  // Any unit vector ⊥ n: cross with the coordinate axis least aligned with n (well conditioned).
  Eigen::Index k = 0;
  f.n.cwiseAbs().minCoeff(&k);
  f.e1 = f.n.cross(Eigen::Vector3d::Unit(k)).normalized();
  f.e2 = f.n.cross(f.e1);
  return f;
}

Eigen::Matrix<double, 6, 6> kcr_circle3(const Circle3& truth, const Eigen::Matrix3Xd& true_points,
                                        double sigma) {
  const Circle3Frame f = circle3_frame(truth);
  Eigen::Matrix<double, 6, 6> F = Eigen::Matrix<double, 6, 6>::Zero();
  for (Eigen::Index i = 0; i < true_points.cols(); ++i) {
    const Eigen::Vector3d d = true_points.col(i) - truth.center;
    const double cos_phi = d.dot(f.e1) / truth.radius;
    const double sin_phi = d.dot(f.e2) / truth.radius;
    Eigen::Matrix<double, 6, 1> radial, normal;
    radial << cos_phi, sin_phi, 0.0, 0.0, 0.0, 1.0;
    normal << 0.0, 0.0, 1.0, truth.radius * sin_phi, -truth.radius * cos_phi, 0.0;
    F += radial * radial.transpose() + normal * normal.transpose();
  }
  return sigma * sigma * F.inverse();
}

Eigen::Matrix<double, 6, 1> circle3_error(const Circle3& truth, const Circle3& estimate) {
  const Circle3Frame f = circle3_frame(truth);
  Eigen::Vector3d n_hat = estimate.normal.normalized();
  if (n_hat.dot(f.n) < 0.0) n_hat = -n_hat;
  // n̂ ≈ n + w × n with w ⊥ n  ⇒  w ≈ n × n̂ (exact direction; magnitude sin of the tilt).
  const Eigen::Vector3d w = f.n.cross(n_hat);
  const Eigen::Vector3d dc = estimate.center - truth.center;
  Eigen::Matrix<double, 6, 1> e;
  e << dc.dot(f.e1), dc.dot(f.e2), dc.dot(f.n), w.dot(f.e1), w.dot(f.e2),
      estimate.radius - truth.radius;
  return e;
}

std::vector<std::string> circle3_kcr_parameters() {
  return {"c_e1", "c_e2", "c_n", "w1", "w2", "R"};
}

double gaussian_norm_median(const Eigen::Matrix2d& C) {
  if (!C.allFinite()) return std::nan("");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(0.5 * (C + C.transpose()));
  const double l1 = eig.eigenvalues()(1), l2 = eig.eigenvalues()(0);
  if (l2 < -1e-12 * std::abs(l1) || l1 < 0.0) return std::nan("");
  if (l1 == 0.0) return 0.0;
  // Median of |Z| = 0.6744897…: the one-dimensional limit, also the answer when λ₂ is so small
  // that the erf argument overflows.
  constexpr double kHalfNormalMedian = 0.6744897501960817;
  if (l2 <= 1e-300 * l1) return kHalfNormalMedian * std::sqrt(l1);
  const auto cdf = [&](double m) {
    // u = (m/√λ₁)·sin θ removes the square-root end points; composite Simpson in θ.
    const double a = m / std::sqrt(l1);
    constexpr int kIntervals = 256;
    const double h = std::numbers::pi / kIntervals;
    double sum = 0.0;
    for (int k = 0; k <= kIntervals; ++k) {
      const double theta = -0.5 * std::numbers::pi + k * h;
      const double u = a * std::sin(theta);
      const double rest = std::max(0.0, m * m - l1 * u * u);
      const double f = std::exp(-0.5 * u * u) / std::sqrt(2.0 * std::numbers::pi) *
                       std::erf(std::sqrt(rest / (2.0 * l2))) * a * std::cos(theta);
      sum += f * (k == 0 || k == kIntervals ? 1.0 : (k % 2 ? 4.0 : 2.0));
    }
    return sum * h / 3.0;
  };
  // The median lies between the two limits 0.674·√λ₁ and 1.18·√(λ₁ + λ₂).
  double lo = kHalfNormalMedian * std::sqrt(l1), hi = 1.2 * std::sqrt(l1 + l2);
  for (int it = 0; it < 100 && hi - lo > 1e-13 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (cdf(mid) < 0.5 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

template <int N>
double mahalanobis_squared(const Eigen::Matrix<double, N, 1>& e,
                           const Eigen::Matrix<double, N, N>& K) {
  const Eigen::LLT<Eigen::Matrix<double, N, N>> llt(K);
  if (llt.info() != Eigen::Success) return std::nan("");
  return e.dot(llt.solve(e));
}

template double mahalanobis_squared<3>(const Eigen::Vector3d&, const Eigen::Matrix3d&);
template double mahalanobis_squared<6>(const Eigen::Matrix<double, 6, 1>&,
                                       const Eigen::Matrix<double, 6, 6>&);

template <int N>
void compare_with_kcr(const Eigen::Matrix<double, N, 1>& e, const Eigen::Matrix<double, N, N>& K,
                      TrialRecord& r) {
  static_assert(N <= kMaxKcrParameters);
  r.q = mahalanobis_squared<N>(e, K);
  if (!std::isfinite(r.q)) return;
  for (int k = 0; k < N; ++k) r.kcr_ratio[static_cast<std::size_t>(k)] = e[k] * e[k] / K(k, k);
}

template void compare_with_kcr<3>(const Eigen::Vector3d&, const Eigen::Matrix3d&, TrialRecord&);
template void compare_with_kcr<6>(const Eigen::Matrix<double, 6, 1>&,
                                  const Eigen::Matrix<double, 6, 6>&, TrialRecord&);

}  // namespace arcid::exp
