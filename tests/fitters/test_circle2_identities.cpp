// Identities between the 2D fitters that hold in exact arithmetic (docs/methods.md §3): Kåsa ≡
// Thomas–Chan, Pratt and Hyper share centre and η, and the three geometric fitters converge to
// the same minimum. Plus the behaviours only some methods have (raw power sums, iteration caps,
// runaways, Karimäki's correction).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "arcid/core/normalize.hpp"
#include "arcid/fitters/circle2/hyper.hpp"
#include "arcid/fitters/circle2/karimaki.hpp"
#include "arcid/fitters/circle2/kasa.hpp"
#include "arcid/fitters/circle2/landau.hpp"
#include "arcid/fitters/circle2/lm.hpp"
#include "arcid/fitters/circle2/pratt.hpp"
#include "arcid/fitters/circle2/thomas.hpp"
#include "arcid/fitters/circle2/trust_region.hpp"
#include "arcid/fitters/registry.hpp"
#include "arcs.hpp"
#include "eigen_assert.hpp"

namespace arcid {
namespace {

using std::numbers::pi;

// Noisy arcs of decreasing span (full circle to 60°), some far from the origin.
struct Case {
  std::string name;
  Eigen::Matrix2Xd points;
};

std::vector<Case> noisy_cases() {
  std::vector<Case> cases;
  const Circle2 c{{0.7, -1.3}, 2.0};
  const Circle2 far{{1e3, 2e3}, 1.0};
  cases.push_back({"full", test::add_noise(test::arc_points(c, 0.1, 2 * pi * 29 / 30, 30), 0.05,
                                           test::seed_for("identities-full"))});
  cases.push_back({"arc120", test::add_noise(test::arc_points(c, 1.0, 2 * pi / 3, 25), 0.05,
                                             test::seed_for("identities-arc120"))});
  cases.push_back({"arc60", test::add_noise(test::arc_points(far, -0.4, pi / 3, 20), 0.05,
                                            test::seed_for("identities-arc60"))});
  cases.push_back({"arc60b", test::add_noise(test::arc_points(far, 2.0, pi / 3, 40), 0.03,
                                             test::seed_for("identities-arc60b"))});
  return cases;
}

void expect_ok(const Circle2Fit& fit) {
  ASSERT_EQ(fit.summary.status, FitStatus::ok) << fit.summary.message;
}

TEST(Circle2Identities, KasaEqualsThomasChanOnCentredData) {
  for (const auto& [name, p] : noisy_cases()) {
    SCOPED_TRACE(name);
    const Circle2Fit kasa = fit_circle_kasa(p);
    const Circle2Fit thomas = fit_circle_thomas(p);
    expect_ok(kasa);
    expect_ok(thomas);
    // Both solve the same 2×2 system by Cramer's rule from O(1) sums of the same normalized
    // points, so they differ by rounding times its condition number (≲ 1e3 on a 60° arc):
    // 1e-12 relative to the spread of the data, plus a few ulps of the centroid added back.
    const Normalization2 norm = compute_normalization<2>(p);
    const double tol =
        1e-12 * norm.scale + 8.0 * std::numeric_limits<double>::epsilon() * norm.centroid.norm();
    ARCID_EXPECT_NEAR(thomas.circle.center, kasa.circle.center, tol);
    EXPECT_NEAR(thomas.circle.radius, kasa.circle.radius, tol);
    // Same objective (Kåsa's, normalized units) evaluated from different sums.
    EXPECT_NEAR(thomas.summary.final_cost, kasa.summary.final_cost,
                1e-10 * kasa.summary.final_cost);
  }
}

TEST(Circle2Identities, PrattAndHyperShareCentreAndEta) {
  for (const auto& [name, p] : noisy_cases()) {
    SCOPED_TRACE(name);
    const Circle2Fit pratt = fit_circle_pratt(p);
    const Circle2Fit hyper = fit_circle_hyper(p);
    expect_ok(pratt);
    expect_ok(hyper);
    const double s = compute_normalization<2>(p).scale;
    // Two SVD + eigen solves with different constraint matrices: rounding ~1e-13 of the
    // normalized radius, amplified by the arc's conditioning; 1e-10 of the data's spread.
    ARCID_EXPECT_NEAR(pratt.circle.center, hyper.circle.center, 1e-10 * s);
    // The same generalized eigenvalue η (final_cost, normalized units) ...
    const double eta = hyper.summary.final_cost;
    EXPECT_NEAR(pratt.summary.final_cost, eta, 1e-9 * eta);
    // ... and R_P² − R_H² = 4η in normalized units (docs/methods.md §3). The difference is ~σ² of
    // R², so rounding of R² (~1e-15·R²) limits it: 1e-9 relative to 4η·s² ≈ 4σ².
    const double diff =
        pratt.circle.radius * pratt.circle.radius - hyper.circle.radius * hyper.circle.radius;
    EXPECT_GT(eta, 0.0);
    EXPECT_NEAR(diff, 4.0 * eta * s * s, 1e-9 * pratt.circle.radius * pratt.circle.radius);
  }
}

// Smallest eigenvalue of JᵀJ/n at a circle, in normalized coordinates: the curvature of F/2n in
// its flattest direction (Gauss–Newton; the residual term is O(σ) smaller).
double smallest_curvature(const Eigen::Matrix2Xd& p, const Circle2& c) {
  const Normalization2 norm = compute_normalization<2>(p);
  const Eigen::Matrix2Xd q = norm.apply(p);
  const Eigen::Vector2d center = (c.center - norm.centroid) / norm.scale;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (Eigen::Index i = 0; i < q.cols(); ++i) {
    const Eigen::Vector2d d = q.col(i) - center;
    const Eigen::Vector3d row(-d.x() / d.norm(), -d.y() / d.norm(), -1.0);
    H += row * row.transpose();
  }
  H /= static_cast<double>(q.cols());
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(H).eigenvalues()[0];
}

TEST(Circle2Identities, GeometricFitsConvergeToTheSameMinimum) {
  for (const auto& [name, p] : noisy_cases()) {
    SCOPED_TRACE(name);
    const Circle2Fit lm = fit_circle_lm(p);
    expect_ok(lm);
    // The reference meets the gradient rule, or stops because no step decreases F in floating
    // point: on the flat 60° minima F cannot resolve the last ~1e-9 of R, and which of the two
    // happens depends on rounding in the Hyper start. It is then within cost_tol (below).
    const bool lm_by_cost =
        lm.summary.message == "converged (no step decreases F in floating point)";
    ASSERT_TRUE(lm.summary.message == "converged (gradient)" || lm_by_cost) << lm.summary.message;
    Circle2LmOptions lm_kasa_start;
    lm_kasa_start.start = Circle2Start::kasa;
    Circle2LandauOptions fast;
    fast.accelerated = true;
    Circle2TrustRegionOptions dogleg;
    dogleg.strategy = Circle2TrustRegionOptions::Strategy::dogleg;
    std::vector<std::pair<std::string, Circle2Fit>> others{
        {"lm from kasa", fit_circle_lm(p, lm_kasa_start)},
        {"trust-region", fit_circle_trust_region(p)},
        {"trust-region dogleg", fit_circle_trust_region(p, dogleg)},
        {"landau", fit_circle_landau(p)},
        {"landau accelerated", fit_circle_landau(p, fast)},
    };
    // Every registered method that claims the geometric minimum, with its defaults.
    for (const Circle2Method& m : circle2_methods()) {
      if (m.geometric_minimum) others.emplace_back(std::string(m.name), m.fit(p));
    }
    // Each fit stops with max_j |∂(F/2n)/∂θ_j| ≤ g = 1e-12·max(1, R) (normalized units), so it is
    // within √3·g/λ_min of the minimum, λ_min the flattest curvature of F/2n; two fits are within
    // twice that, and a factor 2 covers the Gauss–Newton approximation of the curvature. On the
    // 60° arcs this is ~1e-8 of R, on the full circle ~1e-12: tight, and set by the stopping rule.
    const Normalization2 norm = compute_normalization<2>(p);
    const double R = lm.circle.radius / norm.scale;
    const double n = static_cast<double>(p.cols());
    const double lambda_min = smallest_curvature(p, lm.circle);
    const double gradient_tol =
        4.0 * std::sqrt(3.0) * 1e-12 * std::max(1.0, R) / lambda_min * norm.scale;
    // Ceres may instead stop when a step leaves F exactly unchanged: F resolves changes of
    // ε·F ≈ n·λ_min·δ², so it is then within δ = √(ε·F/(n·λ_min)) of the minimum; 4δ.
    const double cost_tol = 4.0 *
                            std::sqrt(std::numeric_limits<double>::epsilon() *
                                      lm.summary.final_cost / (n * lambda_min)) *
                            norm.scale;
    for (const auto& [other_name, fit] : others) {
      SCOPED_TRACE(other_name);
      expect_ok(fit);
      const bool by_cost = fit.summary.message == "converged (cost unchanged in floating point)";
      const double tol = by_cost || lm_by_cost ? std::max(gradient_tol, cost_tol) : gradient_tol;
      ARCID_EXPECT_NEAR(fit.circle.center, lm.circle.center, tol);
      EXPECT_NEAR(fit.circle.radius, lm.circle.radius, tol);
      EXPECT_NEAR(fit.summary.final_cost, lm.summary.final_cost, 1e-12 * lm.summary.final_cost);
    }
  }
}

TEST(Circle2Identities, AcceleratedLandauTakesFarFewerPasses) {
  // Plain Landau converges linearly with a rate → 1 on short arcs; SQUAREM extrapolates along the
  // slow direction. Iteration counts are a property of the algorithm, not of the machine.
  const Eigen::Matrix2Xd p =
      test::add_noise(test::arc_points(Circle2{{1, 2}, 1.0}, 0.3, pi / 3, 20), 0.05,
                      test::seed_for("landau-passes"));
  Circle2LandauOptions fast;
  fast.accelerated = true;
  const Circle2Fit plain = fit_circle_landau(p);
  const Circle2Fit accelerated = fit_circle_landau(p, fast);
  expect_ok(plain);
  expect_ok(accelerated);
  EXPECT_GT(plain.summary.iterations, 1000);
  EXPECT_LT(accelerated.summary.iterations, plain.summary.iterations / 20);
}

TEST(Circle2Identities, IterationCapGivesMaxIterationsWithAnEstimate) {
  const Eigen::Matrix2Xd p =
      test::add_noise(test::arc_points(Circle2{{1, 2}, 1.0}, 0.3, pi / 3, 20), 0.05,
                      test::seed_for("iteration-cap"));
  Circle2LandauOptions landau;
  landau.max_iterations = 5;
  Circle2LmOptions lm;
  lm.max_iterations = 1;
  Circle2TrustRegionOptions tr;
  tr.max_iterations = 1;
  for (const Circle2Fit& fit :
       {fit_circle_landau(p, landau), fit_circle_lm(p, lm), fit_circle_trust_region(p, tr)}) {
    EXPECT_EQ(fit.summary.status, FitStatus::max_iterations) << fit.summary.message;
    EXPECT_TRUE(fit.summary.output_written);
    EXPECT_TRUE(fit.circle.center.allFinite());
    EXPECT_GT(fit.circle.radius, 0.0);
  }
}

TEST(Circle2Identities, RunawayFromTheWrongSideIsNeverOk) {
  // Chernov's "W example" (docs/methods.md §2.12): the algebraic starts lie on the wrong side of a
  // flat sample and plain geometric descent drifts towards a line, or (from Kåsa) stops at a local
  // minimum that fits worse than a straight line. Neither is a finite circle worth reporting.
  Eigen::Matrix2Xd p(2, 5);
  p << 0, 1, -1, 10, -10,  //
      2, -1.001, -1.001, 0.001, 0.001;
  for (const Circle2Start start :
       {Circle2Start::hyper, Circle2Start::taubin, Circle2Start::pratt, Circle2Start::kasa}) {
    Circle2LmOptions lm;
    lm.start = start;
    Circle2TrustRegionOptions tr;
    tr.start = start;
    Circle2LandauOptions landau;
    landau.start = start;
    landau.accelerated = true;
    for (const Circle2Fit& fit :
         {fit_circle_lm(p, lm), fit_circle_trust_region(p, tr), fit_circle_landau(p, landau)}) {
      EXPECT_EQ(fit.summary.status, FitStatus::degenerate_input) << fit.summary.message;
      EXPECT_FALSE(fit.summary.output_written);
    }
  }
}

TEST(Circle2Identities, ThomasRawPowerSumsLoseAccuracyFarFromTheOrigin) {
  const Circle2 truth{{1e5, -1e5}, 1.0};
  const Eigen::Matrix2Xd p = test::arc_points(truth, 0.0, 2 * pi * 39 / 40, 40);
  Circle2ThomasOptions raw;
  raw.raw_power_sums = true;
  const Circle2Fit centred = fit_circle_thomas(p);
  const Circle2Fit uncentred = fit_circle_thomas(p, raw);
  expect_ok(centred);
  // Centred: limited by the input's own rounding, ε·1e5 ≈ 2e-11; 1e-9 leaves room for the fit.
  EXPECT_LT((centred.circle.center - truth.center).norm(), 1e-9);
  EXPECT_NEAR(centred.circle.radius, 1.0, 1e-9);
  // Raw sums of x³ ~ 1e15 cancel to leave the O(1) geometry with ~1e15·ε ≈ 0.1 of absolute
  // error per sum (docs/methods.md §2.9 reports an error of ~1e2). Either the result is visibly
  // wrong (≥ 1e-3, six orders worse than centred) or the fit rejects it.
  if (uncentred.summary.output_written) {
    EXPECT_GT(
        (uncentred.circle.center - truth.center).norm() + std::abs(uncentred.circle.radius - 1.0),
        1e-3);
  }
}

TEST(Circle2Identities, KarimakiCorrectionMovesTowardsPratt) {
  // With unit weights Karimäki's χ² = Σε², ε = ½ρ(‖p − c‖² − R²), is Pratt's objective
  // Σ(‖p − c‖² − R²)²/(4R²), and the closed form minimises it only up to the dropped factor
  // (1 + ρd)². The correction is one Gauss–Newton step towards that minimum, so it must bring
  // the fit much closer to Pratt's than the uncorrected closed form is.
  for (const auto& [name, p] : noisy_cases()) {
    SCOPED_TRACE(name);
    Circle2KarimakiOptions uncorrected;
    uncorrected.correction = false;
    const Circle2Fit pratt = fit_circle_pratt(p);
    const Circle2Fit corrected = fit_circle_karimaki(p);
    const Circle2Fit closed = fit_circle_karimaki(p, uncorrected);
    expect_ok(corrected);
    expect_ok(closed);
    const auto distance = [&](const Circle2Fit& f) {
      return (f.circle.center - pratt.circle.center).norm() +
             std::abs(f.circle.radius - pratt.circle.radius);
    };
    // The step's own error is second order in the correction, which is O(σ²): a factor ≥ 10.
    EXPECT_LT(distance(corrected), 0.1 * distance(closed));
  }
}

}  // namespace
}  // namespace arcid
