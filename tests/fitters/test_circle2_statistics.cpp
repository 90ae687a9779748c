// Seeded statistical checks of the 2D fitters: the essential radius bias of Al-Sharadqah &
// Chernov (docs/methods.md §5) and Karimäki's covariance against the KCR bound and a Monte Carlo
// spread. Trials are few enough to keep the binary fast and many enough that each check can fail.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <string>

#include "arcid/fitters/circle2/hyper.hpp"
#include "arcid/fitters/circle2/karimaki.hpp"
#include "arcid/fitters/circle2/lm.hpp"
#include "arcid/fitters/circle2/pratt.hpp"
#include "arcid/fitters/circle2/taubin.hpp"
#include "arcs.hpp"
#include "eigen_assert.hpp"

namespace arcid {
namespace {

using std::numbers::pi;

// Mean and standard error of a running sample.
struct Sample {
  double sum = 0, sum_sq = 0;
  int n = 0;
  void add(double x) {
    sum += x;
    sum_sq += x * x;
    ++n;
  }
  double mean() const { return sum / n; }
  double standard_error() const {
    const double var = (sum_sq - sum * sum / n) / (n - 1);
    return std::sqrt(var / n);
  }
};

TEST(Circle2Statistics, EssentialRadiusBiasOnAFullCircle) {
  // docs/methods.md §5: n = 400 evenly spaced points on a full circle, σ = 0.05, R = 1. The
  // essential bias of R̂ is k·σ²/R with k = ½ (geometric), 1 (Taubin), 2 (Pratt), 0 (Hyper). The
  // rest is O(σ²/n) and O(σ⁴/R³): with coefficients up to ~20 (Pratt's Monte Carlo mean is 1.97,
  // not 2) that is ≤ 20/n = 0.05 units of σ²/R, and σ²/R² = 0.0025; we allow kModel = 0.05 for it.
  // Per trial sd(R̂) ≈ σ/√n = 0.0025 = 1 unit of σ²/R, so 4000 trials give a standard error of
  // ~0.016 units, and the tolerance is 4 SE + kModel ≈ 0.11 (the SE is the sample's own):
  // adjacent k differ by ≥ 0.5, more than four tolerances, so a wrong bias fails.
  constexpr double kModel = 0.05;
  const Circle2 truth{{0.4, -0.7}, 1.0};
  const int n = 400, trials = 4000;
  const double sigma = 0.05, unit = sigma * sigma / truth.radius;
  const Eigen::Matrix2Xd exact = test::arc_points(truth, 0.0, 2 * pi * (n - 1) / n, n);
  Sample geometric, taubin, pratt, hyper;
  const std::uint64_t seed = test::seed_for("essential-bias");
  for (int t = 0; t < trials; ++t) {
    const Eigen::Matrix2Xd p = test::add_noise(exact, sigma, seed + t);
    const Circle2Fit fits[] = {fit_circle_lm(p), fit_circle_taubin(p), fit_circle_pratt(p),
                               fit_circle_hyper(p)};
    Sample* samples[] = {&geometric, &taubin, &pratt, &hyper};
    for (int m = 0; m < 4; ++m) {
      ASSERT_EQ(fits[m].summary.status, FitStatus::ok) << "trial " << t << " method " << m;
      samples[m]->add((fits[m].circle.radius - truth.radius) / unit);
    }
  }
  const struct {
    const char* name;
    const Sample& sample;
    double k;
  } expected[] = {{"geometric", geometric, 0.5},
                  {"taubin", taubin, 1.0},
                  {"pratt", pratt, 2.0},
                  {"hyper", hyper, 0.0}};
  for (const auto& [name, sample, k] : expected) {
    SCOPED_TRACE(name);
    ASSERT_LT(sample.standard_error(), 0.025);  // the check has the power claimed above
    EXPECT_NEAR(sample.mean(), k, 4.0 * sample.standard_error() + kModel);
  }
}

// KCR covariance of (a, b, R) for isotropic noise σ: σ²(JᵀJ)⁻¹, J_i = (−cos θ_i, −sin θ_i, −1)
// at the true circle (docs/methods.md §4.1).
Eigen::Matrix3d kcr(const Eigen::Matrix2Xd& exact, const Circle2& truth, double sigma) {
  Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
  for (Eigen::Index i = 0; i < exact.cols(); ++i) {
    const Eigen::Vector2d u = (exact.col(i) - truth.center).normalized();
    const Eigen::Vector3d row(-u.x(), -u.y(), -1.0);
    JtJ += row * row.transpose();
  }
  return sigma * sigma * JtJ.inverse();
}

TEST(Circle2Statistics, KarimakiParametersOnExactData) {
  const Circle2 truth{{1.0, 2.0}, 1.5};
  const Eigen::Matrix2Xd p = test::arc_points(truth, 0.5, 2.0, 30);
  const KarimakiFit fit = fit_circle_karimaki_with_covariance(p);
  ASSERT_EQ(fit.fit.summary.status, FitStatus::ok);
  const KarimakiParameters& k = fit.parameters;
  // Exact data, ~1e3 ulps of the O(1) quantities.
  constexpr double kTol = 1e-12;
  ARCID_EXPECT_NEAR(k.reference, p.col(30 / 3), 0.0);
  EXPECT_NEAR(k.d, 0.0, kTol);  // O is on the circle
  // The points run counter-clockwise about the centre, which lies to the left of the travel:
  // ρ < 0, tangent along the travel.
  EXPECT_NEAR(k.rho, -1.0 / truth.radius, kTol);
  const Eigen::Vector2d tangent(std::cos(k.phi), std::sin(k.phi));
  const Eigen::Vector2d radial = (k.reference - truth.center).normalized();
  EXPECT_NEAR(tangent.dot(radial), 0.0, kTol);
  EXPECT_GT(tangent.dot(p.col(29) - p.col(0)), 0.0);
  const Eigen::Vector2d centre =
      k.reference + (k.d + 1.0 / k.rho) * Eigen::Vector2d(std::sin(k.phi), -std::cos(k.phi));
  ARCID_EXPECT_NEAR(centre, truth.center, kTol);
  // Clockwise data: the sign of ρ flips, the circle does not.
  const Eigen::Matrix2Xd reversed = p.rowwise().reverse();
  const KarimakiFit back = fit_circle_karimaki_with_covariance(reversed);
  ASSERT_EQ(back.fit.summary.status, FitStatus::ok);
  EXPECT_NEAR(back.parameters.rho, 1.0 / truth.radius, kTol);
  ARCID_EXPECT_NEAR(back.fit.circle.center, truth.center, kTol);
}

TEST(Circle2Statistics, KarimakiCovarianceEqualsKcrOnExactData) {
  // On exact data Karimäki's ε has the gradient of the geometric distance, so his error matrix
  // mapped to (a, b, R) must be σ²(JᵀJ)⁻¹ exactly (up to the rounding of two 3×3 inversions of
  // a matrix whose condition grows like α⁻⁴ on short arcs: 1e-8 relative).
  const double sigma = 0.01;
  Circle2KarimakiOptions options;
  options.noise_sigma = sigma;
  for (const double span : {2 * pi * 29 / 30, 2.0, pi / 3}) {
    SCOPED_TRACE("span " + std::to_string(span));
    const Circle2 truth{{-3.0, 1.0}, 2.0};
    const Eigen::Matrix2Xd p = test::arc_points(truth, 1.0, span, 30);
    const KarimakiFit fit = fit_circle_karimaki_with_covariance(p, options);
    ASSERT_EQ(fit.fit.summary.status, FitStatus::ok);
    EXPECT_EQ(fit.parameters.sigma, sigma);
    const Eigen::Matrix3d expected = kcr(p, truth, sigma);
    ARCID_EXPECT_NEAR(fit.parameters.covariance_center_radius, expected,
                      1e-8 * expected.cwiseAbs().maxCoeff());
  }
}

TEST(Circle2Statistics, KarimakiCovarianceMatchesMonteCarloSpread) {
  // 120° arc, n = 30, σ = 1e-3 ≪ R: first-order theory holds to O(σ/R·…) ≈ 1e-3 relative. The
  // Monte Carlo standard deviation of each of (a, b, R) has relative standard error 1/√(2T)
  // (1.6 % for T = 2000); we allow 4 of them. Off-diagonals: the sample correlation's standard
  // error is (1 − r²)/√T; 4 of them. The estimated σ̂² = χ²/(n − 3) must average σ² within 4 SE.
  const Circle2 truth{{1.0, 2.0}, 1.0};
  const int n = 30, trials = 2000;
  const double sigma = 1e-3;
  const Eigen::Matrix2Xd exact = test::arc_points(truth, 0.3, 2 * pi / 3, n);
  Circle2KarimakiOptions given;
  given.noise_sigma = sigma;
  const KarimakiFit reference = fit_circle_karimaki_with_covariance(exact, given);
  ASSERT_EQ(reference.fit.summary.status, FitStatus::ok);
  const Eigen::Matrix3d predicted = reference.parameters.covariance_center_radius;

  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sum_outer = Eigen::Matrix3d::Zero();
  Sample sigma_ratio;
  const std::uint64_t seed = test::seed_for("karimaki-covariance");
  for (int t = 0; t < trials; ++t) {
    const KarimakiFit fit =
        fit_circle_karimaki_with_covariance(test::add_noise(exact, sigma, seed + t));
    ASSERT_EQ(fit.fit.summary.status, FitStatus::ok);
    const Eigen::Vector3d x(fit.fit.circle.center.x(), fit.fit.circle.center.y(),
                            fit.fit.circle.radius);
    sum += x;
    sum_outer += x * x.transpose();
    sigma_ratio.add(fit.parameters.sigma * fit.parameters.sigma / (sigma * sigma));
  }
  const Eigen::Vector3d mean = sum / trials;
  const Eigen::Matrix3d sample = (sum_outer - trials * mean * mean.transpose()) / (trials - 1);
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("parameter " + std::to_string(i));
    EXPECT_NEAR(std::sqrt(sample(i, i) / predicted(i, i)), 1.0, 4.0 / std::sqrt(2.0 * trials));
    for (int j = i + 1; j < 3; ++j) {
      const double r_pred = predicted(i, j) / std::sqrt(predicted(i, i) * predicted(j, j));
      const double r_mc = sample(i, j) / std::sqrt(sample(i, i) * sample(j, j));
      EXPECT_NEAR(r_mc, r_pred, 4.0 * (1.0 - r_pred * r_pred) / std::sqrt(trials) + 1e-3);
    }
  }
  EXPECT_NEAR(sigma_ratio.mean(), 1.0, 4.0 * sigma_ratio.standard_error());
}

}  // namespace
}  // namespace arcid
