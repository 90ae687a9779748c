#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "arcid/experiments/kcr.hpp"
#include "arcid/fitters/circle2/hyper.hpp"
#include "arcid/fitters/registry.hpp"
#include "arcs.hpp"
#include "eigen_assert.hpp"

namespace arcid::exp {
namespace {

using std::numbers::pi;

TEST(Kcr2, MatchesTheDissertationSettingTable) {
  // docs/methods.md §4.3: 60° arc, σ = 0.06, R = 1, evenly spaced including the endpoints.
  const Circle2 truth{{0, 0}, 1.0};
  struct Row {
    int n;
    double sd_a, sd_b, sd_R;
  };
  for (const Row row : {Row{20, 0.305, 0.044, 0.290}, Row{100, 0.147, 0.020, 0.140}}) {
    const Eigen::Matrix3d K =
        kcr_circle2(truth, test::arc_points(truth, -pi / 6, pi / 3, row.n), 0.06);
    // The table is rounded to 3 decimals: ±0.0005 (+ rounding of the ratio for sd(b)).
    EXPECT_NEAR(std::sqrt(K(0, 0)), row.sd_a, 6e-4) << row.n;
    EXPECT_NEAR(std::sqrt(K(1, 1)), row.sd_b, 6e-4) << row.n;
    EXPECT_NEAR(std::sqrt(K(2, 2)), row.sd_R, 6e-4) << row.n;
    EXPECT_LT(K(0, 2) / std::sqrt(K(0, 0) * K(2, 2)), -0.998);
  }
}

TEST(GaussianNormMedian, KnownLimits) {
  // Isotropic: ‖e‖ is Rayleigh(σ), median σ√(2 ln 2); one-dimensional: 0.6745σ (median of |Z|).
  EXPECT_NEAR(gaussian_norm_median(Eigen::Matrix2d::Identity() * 4.0),
              2.0 * std::sqrt(2.0 * std::log(2.0)), 1e-9);
  EXPECT_NEAR(gaussian_norm_median(Eigen::Vector2d(9.0, 0.0).asDiagonal()),
              3.0 * 0.6744897501960817, 1e-12);
  // Rotation invariance: the same eigenvalues in another frame.
  const double c = std::cos(0.7), s = std::sin(0.7);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  const Eigen::Matrix2d D = Eigen::Vector2d(1.0, 0.04).asDiagonal();
  EXPECT_NEAR(gaussian_norm_median(R * D * R.transpose()), gaussian_norm_median(D), 1e-9);
  EXPECT_TRUE(std::isnan(gaussian_norm_median(-Eigen::Matrix2d::Identity())));
}

TEST(GaussianNormMedian, AgreesWithMonteCarlo) {
  // λ = (1, 0.01), as anisotropic as the 60° arc's centre block: the sample median of 200 000
  // draws has a standard error ≈ 1.253·σ_m/√n ≈ 0.002 relative; 0.01 is five of them.
  std::mt19937_64 engine(7);
  std::normal_distribution<double> z;
  std::vector<double> norms;
  for (int k = 0; k < 200000; ++k) norms.push_back(std::hypot(z(engine), 0.1 * z(engine)));
  std::nth_element(norms.begin(), norms.begin() + 100000, norms.end());
  const double expected = norms[100000];
  EXPECT_NEAR(gaussian_norm_median(Eigen::Vector2d(1.0, 0.01).asDiagonal()) / expected, 1.0, 0.01);
}

TEST(Kcr2, DiscreteBoundConvergesToTheClosedForm) {
  // The closed form is the continuous limit: with 20 000 points the midpoint-rule error of the
  // moments is O(1/n²) relative, far below the 1e-6 asked here.
  const double alpha = 0.6;
  const int n = 20000;
  const Circle2 truth{{0, 0}, 1.0};
  Eigen::Matrix2Xd p(2, n);
  for (int i = 0; i < n; ++i) {
    const double t = -alpha + 2 * alpha * (i + 0.5) / n;
    p.col(i) << std::cos(t), std::sin(t);
  }
  const Eigen::Matrix3d discrete = kcr_circle2(truth, p, 0.01);
  const Eigen::Matrix3d closed = kcr_circle2_uniform_arc(alpha, n, 0.01);
  EXPECT_LT(((discrete - closed).array() / closed.cwiseAbs().maxCoeff()).abs().maxCoeff(), 1e-6);
}

TEST(Kcr2, MonteCarloOfAnEfficientFitAtSmallNoise) {
  // Hyper's leading-order covariance is KCR (Al-Sharadqah & Chernov 2009). At σ = 1e-4 on a
  // 120° arc the second-order terms are ~σ/R·KCR-relative ≈ 1e-3, so the empirical mean of
  // q = eᵀKCR⁻¹e must be 3 within Monte Carlo error: sd(q) = √6 for χ²₃, 4000 trials → se 0.039;
  // ±0.15 is ~4 standard errors.
  const Circle2 truth{{1, 2}, 3.0};
  const Eigen::Matrix2Xd exact = test::arc_points(truth, 0.5, 2 * pi / 3, 30);
  const double sigma = 1e-4;
  const Eigen::Matrix3d K = kcr_circle2(truth, exact, sigma);
  // Per parameter, e_k²/KCR_kk ~ χ²₁ (sd √2): its mean has se 0.022, and ±0.1 is 4.5 of them.
  const int trials = 4000;
  double q_sum = 0.0;
  Eigen::Array3d ratio_sum = Eigen::Array3d::Zero();
  for (int t = 0; t < trials; ++t) {
    const auto fit = fit_circle_hyper(test::add_noise(exact, sigma, 1000 + t));
    ASSERT_TRUE(fit.summary.ok());
    const Eigen::Vector3d e(fit.circle.center.x() - 1, fit.circle.center.y() - 2,
                            fit.circle.radius - 3);
    TrialRecord r;
    compare_with_kcr<3>(e, K, r);
    q_sum += r.q;
    for (int k = 0; k < 3; ++k) ratio_sum[k] += r.kcr_ratio[static_cast<std::size_t>(k)];
  }
  EXPECT_NEAR(q_sum / trials, 3.0, 0.15);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(ratio_sum[k] / trials, 1.0, 0.1) << "parameter " << k;
}

TEST(Kcr3, InPlaneBlockIsThe2DBoundAndTheRestDecouples) {
  // The radial rows touch only (c·e1, c·e2, R) and the normal rows only (c·n, w1, w2): the
  // Fisher information is block diagonal, and its in-plane block is the 2D KCR of the same arc.
  const Circle3 truth{{1, -2, 0.5}, Eigen::Vector3d(1, 2, 2).normalized(), 4.0};
  const Circle3Frame f = circle3_frame(truth);
  const int n = 25;
  Eigen::Matrix3Xd p(3, n);
  Eigen::Matrix2Xd q(2, n);
  for (int i = 0; i < n; ++i) {
    const double t = 0.3 + 1.7 * i / (n - 1);
    q.col(i) << 4.0 * std::cos(t), 4.0 * std::sin(t);
    p.col(i) = truth.center + q(0, i) * f.e1 + q(1, i) * f.e2;
  }
  const auto K3 = kcr_circle3(truth, p, 0.01);
  const Eigen::Matrix3d K2 = kcr_circle2(Circle2{{0, 0}, 4.0}, q, 0.01);
  const int in_plane[3] = {0, 1, 5};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(K3(in_plane[i], in_plane[j]), K2(i, j), 1e-12 * K2.cwiseAbs().maxCoeff());
    }
    for (int j : {2, 3, 4}) EXPECT_NEAR(K3(in_plane[i], j), 0.0, 1e-15);
  }
}

TEST(Kcr3, MonteCarloOfTheMaximumLikelihoodFitAtSmallNoise) {
  // geometric3d is the orthogonal-distance ML circle in space: efficient to first order, so at
  // σ = 1e-4·R the mean of q = eᵀKCR⁻¹e over trials must be 6 (χ²₆). sd(χ²₆) = √12; 1500 trials
  // give a standard error of 0.09, and ±0.45 is 5 of them (second-order terms are ~σ/R ≈ 1e-4).
  const Circle3 truth{{10, -5, 3}, Eigen::Vector3d(0.3, -1, 2).normalized(), 2.0};
  const Circle3Frame f = circle3_frame(truth);
  const int n = 30;
  Eigen::Matrix3Xd exact(3, n);
  for (int i = 0; i < n; ++i) {
    const double t = 0.2 + 2.6 * i / (n - 1);  // a 149° arc
    exact.col(i) = truth.center + truth.radius * (std::cos(t) * f.e1 + std::sin(t) * f.e2);
  }
  const double sigma = 2e-4;
  const auto K = kcr_circle3(truth, exact, sigma);
  const PlaneMethod* plane = find_plane_method("svd");
  const Circle3Method* ml = find_circle3_method("geometric3d");
  ASSERT_NE(plane, nullptr);
  ASSERT_NE(ml, nullptr);
  // Per parameter, e_k²/KCR_kk ~ χ²₁: se of its mean √2/√1500 = 0.037, ±0.18 is 5 of them.
  const int trials = 1500;
  double q_sum = 0.0;
  Eigen::Array<double, 6, 1> ratio_sum = Eigen::Array<double, 6, 1>::Zero();
  for (int t = 0; t < trials; ++t) {
    const Circle3Fit fit = ml->fit(test::add_noise(exact, sigma, 5000 + t), plane->fit);
    ASSERT_TRUE(fit.summary.ok()) << fit.summary.message;
    TrialRecord r;
    compare_with_kcr<6>(circle3_error(truth, fit.circle), K, r);
    q_sum += r.q;
    for (int k = 0; k < 6; ++k) ratio_sum[k] += r.kcr_ratio[static_cast<std::size_t>(k)];
  }
  EXPECT_NEAR(q_sum / trials, 6.0, 0.45);
  const auto names = circle3_kcr_parameters();
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(ratio_sum[k] / trials, 1.0, 0.18) << names[static_cast<std::size_t>(k)];
  }
}

TEST(Kcr3, ErrorVectorOfAKnownPerturbation) {
  const Circle3 truth{{0, 0, 0}, {0, 0, 1}, 2.0};
  const Circle3Frame f = circle3_frame(truth);
  const double tilt = 1e-3;
  Circle3 est = truth;
  est.center += 0.1 * f.e1 + 0.2 * f.n;
  est.normal = -(std::cos(tilt) * f.n + std::sin(tilt) * f.e2);  // sign must not matter
  est.radius = 2.5;
  const auto e = circle3_error(truth, est);
  // n̂ = n + tilt·e2 = n + w × n with w = n × e2·tilt = −tilt·e1.
  Eigen::Matrix<double, 6, 1> expected;
  expected << 0.1, 0.0, 0.2, -std::sin(tilt), 0.0, 0.5;
  ARCID_EXPECT_NEAR(e, expected, 1e-15);
}

}  // namespace
}  // namespace arcid::exp
