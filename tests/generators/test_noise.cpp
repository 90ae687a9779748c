// Seeded statistical checks of the noise models. Each tolerance is a multiple (kZ) of the
// standard error of the statistic, so a wrong σ, scale, fraction or distribution fails while a
// correct one passes for any seed with probability ≈ 1 − 1e-4 per check.
#include <gtest/gtest.h>

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <numbers>

#include "arcid/generators/noise.hpp"
#include "arcs.hpp"

namespace arcid::gen {
namespace {

constexpr double kZ = 4.0;          // standard errors allowed (two-sided p ≈ 6e-5)
constexpr Eigen::Index kN = 40000;  // points per check

// The noise itself: noisy − exact for exact points at an offset (the noise must not depend on it).
Eigen::Matrix3Xd noise_of(const NoiseModel& model, const char* test_name,
                          Eigen::Array<bool, Eigen::Dynamic, 1>* outlier = nullptr) {
  const Eigen::Matrix3Xd exact = Eigen::Matrix3Xd::Constant(3, kN, 100.0);
  Engine engine(test::seed_for(test_name));
  NoisyPoints3 noisy = add_noise(exact, model, engine);
  if (outlier != nullptr) *outlier = noisy.outlier;
  return noisy.points - exact;
}

double mean(const Eigen::ArrayXd& x) { return x.mean(); }
double variance(const Eigen::ArrayXd& x) { return (x - x.mean()).square().sum() / (x.size() - 1); }

// SE of the sample variance: sqrt((μ4 − σ⁴)/n), with μ4 = κ·σ⁴ (κ = 3 Gaussian, 9/5 uniform).
double variance_se(double sigma, double kurtosis, Eigen::Index n) {
  return sigma * sigma * std::sqrt((kurtosis - 1.0) / static_cast<double>(n));
}

TEST(Noise, GaussianMeanAndVariance) {
  const double sigma = 0.06;
  const Eigen::Matrix3Xd e = noise_of(NoiseModel::gaussian(sigma), "Noise.Gaussian");
  const Eigen::ArrayXd x = e.reshaped().array();
  EXPECT_NEAR(mean(x), 0.0, kZ * sigma / std::sqrt(x.size()));
  EXPECT_NEAR(variance(x), sigma * sigma, kZ * variance_se(sigma, 3.0, x.size()));
  // Coordinates are uncorrelated: the sample correlation of x and y has SE 1/√n.
  const Eigen::ArrayXd ex = e.row(0).array(), ey = e.row(1).array();
  const double corr =
      ((ex - ex.mean()) * (ey - ey.mean())).mean() / std::sqrt(variance(ex) * variance(ey));
  EXPECT_NEAR(corr, 0.0, kZ / std::sqrt(static_cast<double>(kN)));
}

TEST(Noise, AnisotropicPerAxisVariance) {
  const Eigen::Vector3d s(0.01, 0.1, 0.5);
  const Eigen::Matrix3Xd e = noise_of(NoiseModel::anisotropic(s), "Noise.Anisotropic");
  for (int k = 0; k < 3; ++k) {
    const Eigen::ArrayXd x = e.row(k).array();
    EXPECT_NEAR(variance(x), s(k) * s(k), kZ * variance_se(s(k), 3.0, kN)) << "axis " << k;
  }
}

TEST(Noise, UniformBoundsAndVariance) {
  const double sigma = 0.4;
  const Eigen::ArrayXd x = noise_of(NoiseModel::uniform(sigma), "Noise.Uniform").reshaped().array();
  EXPECT_LE(x.abs().maxCoeff(), sigma * std::numbers::sqrt3 + 1e-12);
  // With 120000 draws the largest |x| comes within 1e-3 of the bound (P(miss) = (1−1e-3)^n ≈ 0).
  EXPECT_GT(x.abs().maxCoeff(), sigma * std::numbers::sqrt3 * (1 - 1e-3));
  EXPECT_NEAR(mean(x), 0.0, kZ * sigma / std::sqrt(x.size()));
  EXPECT_NEAR(variance(x), sigma * sigma, kZ * variance_se(sigma, 9.0 / 5.0, x.size()));
}

TEST(Noise, StudentTTailFractionMatchesTheDistribution) {
  const double scale = 0.04, nu = 3.0;
  const Eigen::ArrayXd x =
      noise_of(NoiseModel::student_t(scale, nu), "Noise.StudentT").reshaped().array() / scale;
  for (double k : {1.0, 3.0, 6.0}) {
    const double p = 2.0 * boost::math::cdf(boost::math::complement(
                               boost::math::students_t_distribution<double>(nu), k));
    const double observed = (x.abs() > k).cast<double>().mean();
    EXPECT_NEAR(observed, p, kZ * std::sqrt(p * (1 - p) / x.size())) << "|t| > " << k;
  }
  // Heavier than Gaussian: P(|x| > 6 scale) is ~1e-2 for ν = 3 and 2e-9 for a normal.
  EXPECT_GT((x.abs() > 6.0).cast<double>().mean(),
            100 * 2.0 *
                boost::math::cdf(
                    boost::math::complement(boost::math::normal_distribution<double>(), 6.0)));
  EXPECT_NEAR(x.mean(), 0.0, kZ * std::sqrt(nu / (nu - 2) / x.size()));
}

TEST(Noise, OutlierMixtureFractionAndScales) {
  const double sigma = 0.04, f = 0.1, s = 25.0;
  Eigen::Array<bool, Eigen::Dynamic, 1> outlier;
  const Eigen::Matrix3Xd e =
      noise_of(NoiseModel::outlier_mixture(sigma, f, s), "Noise.Outliers", &outlier);
  const double fraction = outlier.cast<double>().mean();
  EXPECT_NEAR(fraction, f, kZ * std::sqrt(f * (1 - f) / kN));
  Eigen::ArrayXd in(3 * kN), out(3 * kN);
  Eigen::Index ni = 0, no = 0;
  for (Eigen::Index j = 0; j < kN; ++j) {
    for (int k = 0; k < 3; ++k) (outlier(j) ? out(no++) : in(ni++)) = e(k, j);
  }
  EXPECT_NEAR(variance(in.head(ni)), sigma * sigma, kZ * variance_se(sigma, 3.0, ni));
  EXPECT_NEAR(variance(out.head(no)), s * s * sigma * sigma, kZ * variance_se(s * sigma, 3.0, no));
  // Other kinds never flag outliers.
  Eigen::Array<bool, Eigen::Dynamic, 1> none;
  noise_of(NoiseModel::gaussian(sigma), "Noise.Outliers.none", &none);
  EXPECT_FALSE(none.any());
}

TEST(Noise, QuantizedValuesLieOnTheGrid) {
  const double r = 0.05;
  // Exact points off the grid, no Gaussian part: rounding error at most r/2.
  Eigen::Matrix3Xd exact(3, 1000);
  for (Eigen::Index j = 0; j < exact.cols(); ++j) exact.col(j).setConstant(0.0123 * j);
  Engine engine(test::seed_for("Noise.Quantized"));
  const Eigen::Matrix3Xd q = add_noise(exact, NoiseModel::quantized(r), engine).points;
  const Eigen::ArrayXd steps = (q / r).reshaped().array();
  // |x/r − round(x/r)| is rounding noise of one division (values ≤ 250 steps).
  EXPECT_LE((steps - steps.round()).abs().maxCoeff(), 1e-9);
  EXPECT_LE((q - exact).cwiseAbs().maxCoeff(), r / 2 + 1e-12);
  // With a Gaussian part σ ≫ r the error variance is σ² + r²/12 (Sheppard's correction).
  const double sigma = 0.2;
  const Eigen::ArrayXd x =
      noise_of(NoiseModel::quantized(r, sigma), "Noise.Quantized.sigma").reshaped().array();
  const Eigen::ArrayXd grid = x / r;
  EXPECT_LE((grid - grid.round()).abs().maxCoeff(), 1e-9);
  const double v = sigma * sigma + r * r / 12;
  EXPECT_NEAR(variance(x), v, kZ * variance_se(std::sqrt(v), 3.0, x.size()));
}

TEST(Noise, ZeroSigmaKeepsPointsExactAndInvalidModelsAreReported) {
  Engine engine(1);
  const Eigen::Matrix2Xd exact = Eigen::Matrix2Xd::Random(2, 10);
  EXPECT_TRUE((add_noise(exact, NoiseModel::none(), engine).points.array() == exact.array()).all());
  for (const NoiseModel& bad :
       {NoiseModel::gaussian(-1.0), NoiseModel::student_t(1.0, 0.0),
        NoiseModel::outlier_mixture(0.1, 1.5, 10.0), NoiseModel::quantized(0.0, 0.1),
        NoiseModel::anisotropic(Eigen::Vector3d(0.1, -0.1, 0.1)), NoiseModel::gaussian(kNaN)}) {
    EXPECT_FALSE(validate(bad).empty()) << to_string(bad.kind);
    EXPECT_TRUE(add_noise(exact, bad, engine).points.array().isNaN().all()) << to_string(bad.kind);
  }
  EXPECT_TRUE(validate(NoiseModel::student_t(0.04, 3.0)).empty());
}

TEST(Noise, PlanarPointsUseTheFirstTwoAxisSigmas) {
  const Eigen::Vector3d s(0.02, 0.3, 100.0);  // σ_z must not leak into 2D points
  const Eigen::Matrix2Xd exact = Eigen::Matrix2Xd::Zero(2, kN);
  Engine engine(test::seed_for("Noise.Planar"));
  const Eigen::Matrix2Xd e = add_noise(exact, NoiseModel::anisotropic(s), engine).points;
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(variance(e.row(k).transpose().array()), s(k) * s(k),
                kZ * variance_se(s(k), 3.0, kN))
        << "axis " << k;
  }
}

}  // namespace
}  // namespace arcid::gen
