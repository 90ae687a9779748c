// Non-default options of the 2D fitters: the registry suite runs each method with its defaults
// only, so the variants are checked here on exact data and against what they promise.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "arcid/core/normalize.hpp"
#include "arcid/fitters/circle2/karimaki.hpp"
#include "arcid/fitters/circle2/landau.hpp"
#include "arcid/fitters/circle2/lm.hpp"
#include "arcid/fitters/circle2/riemann.hpp"
#include "arcid/fitters/circle2/thomas.hpp"
#include "arcid/fitters/circle2/trust_region.hpp"
#include "arcs.hpp"
#include "eigen_assert.hpp"

namespace arcid {
namespace {

using std::numbers::pi;

// As in the registry suite: closed forms lose a few hundred ulps, iterative fits stop far below
// this, and the 5° arc amplifies rounding by ~(2/α)² ≈ 500.
constexpr double kExact = 1e-9;

struct Variant {
  std::string name;
  std::function<Circle2Fit(Points2)> fit;
};

std::vector<Variant> variants() {
  std::vector<Variant> v;
  v.push_back({"riemann weighted", [](Points2 p) {
                 Circle2RiemannOptions o;
                 o.weighted = true;
                 return fit_circle_riemann(p, o);
               }});
  v.push_back({"riemann scale 4", [](Points2 p) {
                 Circle2RiemannOptions o;
                 o.mean_square_radius = 4.0;
                 return fit_circle_riemann(p, o);
               }});
  v.push_back({"karimaki uncorrected", [](Points2 p) {
                 Circle2KarimakiOptions o;
                 o.correction = false;
                 return fit_circle_karimaki(p, o);
               }});
  v.push_back({"landau accelerated", [](Points2 p) {
                 Circle2LandauOptions o;
                 o.accelerated = true;
                 return fit_circle_landau(p, o);
               }});
  for (const Circle2Start start : {Circle2Start::taubin, Circle2Start::kasa, Circle2Start::pratt}) {
    const std::string s = start == Circle2Start::taubin ? "taubin"
                          : start == Circle2Start::kasa ? "kasa"
                                                        : "pratt";
    v.push_back({"lm from " + s, [start](Points2 p) {
                   Circle2LmOptions o;
                   o.start = start;
                   return fit_circle_lm(p, o);
                 }});
    v.push_back({"landau from " + s, [start](Points2 p) {
                   Circle2LandauOptions o;
                   o.start = start;
                   return fit_circle_landau(p, o);
                 }});
  }
  v.push_back({"trust-region dogleg", [](Points2 p) {
                 Circle2TrustRegionOptions o;
                 o.strategy = Circle2TrustRegionOptions::Strategy::dogleg;
                 return fit_circle_trust_region(p, o);
               }});
  return v;
}

void expect_circle(const Circle2Fit& fit, const Circle2& truth, double rel_tol) {
  ASSERT_EQ(fit.summary.status, FitStatus::ok) << fit.summary.message;
  ARCID_EXPECT_NEAR(fit.circle.center, truth.center, rel_tol * truth.radius);
  EXPECT_NEAR(fit.circle.radius, truth.radius, rel_tol * truth.radius);
}

TEST(Circle2Options, VariantsRecoverExactCircles) {
  const Circle2 full{{3.0, -2.0}, 5.0}, arc60{{-1.5, 0.25}, 1.0}, arc5{{10.0, 20.0}, 2.0};
  for (const auto& [name, fit] : variants()) {
    SCOPED_TRACE(name);
    expect_circle(fit(test::arc_points(full, 0.3, 2 * pi * 19 / 20, 20)), full, kExact);
    expect_circle(fit(test::arc_points(arc60, 1.0, pi / 3, 20)), arc60, kExact);
    expect_circle(fit(test::arc_points(arc5, -0.4, 5 * pi / 180, 30)), arc5, kExact);
    expect_circle(fit(test::arc_points(full, 0.0, 4.0, 3)), full, kExact);
  }
}

TEST(Circle2Options, VariantsAreEquivariant) {
  // Translation, rotation and scaling together, on noisy data (relative 1e-7, as the registry
  // suite's equivariance tolerance).
  const Eigen::Matrix2Xd p = test::add_noise(
      test::arc_points(Circle2{{0.3, -0.2}, 1.0}, 0.2, 2.0, 25), 0.03, test::seed_for("options"));
  const Eigen::Matrix2d rot = Eigen::Rotation2Dd(0.7).toRotationMatrix();
  const double s = 250.0;
  const Eigen::Vector2d shift(-40.0, 75.0);
  const Eigen::Matrix2Xd q = ((s * rot) * p).colwise() + shift;
  for (const auto& [name, fit] : variants()) {
    SCOPED_TRACE(name);
    const Circle2Fit base = fit(p);
    ASSERT_EQ(base.summary.status, FitStatus::ok) << base.summary.message;
    const Circle2 expected{s * rot * base.circle.center + shift, s * base.circle.radius};
    expect_circle(fit(q), expected, 1e-7 * s / expected.radius);
  }
}

TEST(Circle2Options, ThomasRawPowerSumsAreExactNearTheOrigin) {
  // Near the origin the raw sums are as good as centred ones: the option changes conditioning,
  // not the estimator.
  const Circle2 truth{{0.5, -0.25}, 2.0};
  Circle2ThomasOptions raw;
  raw.raw_power_sums = true;
  expect_circle(fit_circle_thomas(test::arc_points(truth, 0.3, 2.0, 20), raw), truth, kExact);
  const Eigen::Matrix2Xd noisy =
      test::add_noise(test::arc_points(truth, 0.3, 2.0, 20), 0.05, test::seed_for("thomas-raw"));
  expect_circle(fit_circle_thomas(noisy, raw), fit_circle_thomas(noisy).circle, 1e-12);
}

TEST(Circle2Options, WeightedRiemannIsTheSwflAlgebraicFit) {
  // docs/methods.md §2.5: with weights (1 + z)² the sphere-plane residuals equal the planar
  // algebraic residuals P = A·z + B·u + C·v + D and ‖n‖² = (A − D)² + B² + C², so the weighted fit
  // is the algebraic fit with that constraint on the data centred and scaled to ⟨z⟩ = ¼. Solved
  // here independently as the generalized eigenproblem N𝐀 = μM𝐀 (largest μ = 1/smallest η).
  const Eigen::Matrix2Xd p = test::add_noise(
      test::arc_points(Circle2{{4.0, -1.0}, 3.0}, 0.5, 2.5, 30), 0.1, test::seed_for("swfl"));
  const Normalization2 norm = compute_normalization<2>(p);
  const double k = 0.5;  // ⟨z⟩ = k² = ¼ after normalization to ⟨z⟩ = 1
  const Eigen::Matrix2Xd q = k * norm.apply(p);
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  for (Eigen::Index i = 0; i < q.cols(); ++i) {
    const Eigen::Vector4d w(q.col(i).squaredNorm(), q(0, i), q(1, i), 1.0);
    M += w * w.transpose();
  }
  M /= static_cast<double>(q.cols());
  Eigen::Matrix4d N;
  N << 1, 0, 0, -1,  //
      0, 1, 0, 0,    //
      0, 0, 1, 0,    //
      -1, 0, 0, 1;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix4d> eig(N, M);
  ASSERT_EQ(eig.info(), Eigen::Success);
  const Eigen::Vector4d a = eig.eigenvectors().col(3);
  const Eigen::Vector2d centre = -a.segment<2>(1) / (2.0 * a[0]);
  const double r = std::sqrt(a.segment<2>(1).squaredNorm() - 4.0 * a[0] * a[3]) / (2.0 * a[0]);
  const Circle2 expected{norm.unapply(centre / k), std::abs(r) / k * norm.scale};

  Circle2RiemannOptions weighted;
  weighted.weighted = true;
  // Two different eigen-solvers on O(1) matrices: rounding, amplified by the arc's conditioning.
  expect_circle(fit_circle_riemann(p, weighted), expected, 1e-9);
}

TEST(Circle2Options, RiemannDependsOnTheSphereScale) {
  // The sphere map is not scale-invariant (docs/methods.md §2.5): on noisy data the estimate
  // depends on where on the sphere the points land, i.e. on mean_square_radius. (It is equivariant
  // for a fixed option, because the data are normalized first: VariantsAreEquivariant.)
  const Eigen::Matrix2Xd p = test::add_noise(
      test::arc_points(Circle2{{0.0, 0.0}, 1.0}, 0.0, pi / 2, 20), 0.05, test::seed_for("scale"));
  Circle2RiemannOptions big;
  big.mean_square_radius = 4.0;
  const Circle2Fit a = fit_circle_riemann(p), b = fit_circle_riemann(p, big);
  ASSERT_TRUE(a.summary.ok() && b.summary.ok());
  // A difference of order σ²-bias terms (~1e-3), far above rounding (~1e-14).
  EXPECT_GT(std::abs(a.circle.radius - b.circle.radius), 1e-6);
}

TEST(Circle2Options, InvalidRiemannScaleIsAStatus) {
  Circle2RiemannOptions bad;
  bad.mean_square_radius = 0.0;
  const Circle2Fit fit = fit_circle_riemann(test::arc_points(Circle2{{0, 0}, 1}, 0, 2, 10), bad);
  EXPECT_EQ(fit.summary.status, FitStatus::invalid_options);
  EXPECT_FALSE(fit.summary.output_written);
}

}  // namespace
}  // namespace arcid
