// Chernov's "W example" (docs/methods.md §2.12): five points on which plain LM from an algebraic
// start lies on the wrong side of a flat sample and runs away to an ever larger circle. The
// geometric optimum is the circle with centre (0, −3283.3), R = 3283.3 below the points.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "arcid/fitters/circle2/chernov_lesort.hpp"
#include "arcid/fitters/circle2/hyper.hpp"
#include "arcid/fitters/circle2/lm.hpp"
#include "arcid/fitters/circle2/trust_region.hpp"
#include "arcid/fitters/circle3/geometric3d.hpp"
#include "arcid/fitters/registry.hpp"

namespace arcid {
namespace {

Eigen::Matrix2Xd w_example() {
  Eigen::Matrix2Xd p(2, 5);
  p << 0, 1, -1, 10, -10,  //
      2, -1.001, -1.001, 0.001, 0.001;
  return p;
}

// Σ(r_i − R)² of a circle on the raw points.
double geometric_cost(const Eigen::Matrix2Xd& p, const Circle2& c) {
  return ((p.colwise() - c.center).colwise().norm().array() - c.radius).square().sum();
}

// The published optimum is quoted to 5 digits (docs/methods.md §2.12), so 0.05 in centre and
// radius, i.e. 1.5e-5 relative: far below any other stationary point's distance and above the
// quote's rounding.
constexpr double kQuoted = 0.05;

// Every start, including Kåsa's small circle (centre (0, 0.35), R = 6.46), whose descent ends at
// a symmetric saddle worse than the best line and is restarted from that line.
TEST(Circle2WExample, ChernovLesortFindsTheOptimumBelowThePointsFromEveryStart) {
  for (const Circle2Start start :
       {Circle2Start::hyper, Circle2Start::taubin, Circle2Start::kasa, Circle2Start::pratt}) {
    SCOPED_TRACE(static_cast<int>(start));
    const Circle2Fit fit = fit_circle_chernov_lesort(w_example(), {.start = start});
    ASSERT_EQ(fit.summary.status, FitStatus::ok) << fit.summary.message;
    EXPECT_NEAR(fit.circle.center.x(), 0.0, kQuoted);
    EXPECT_NEAR(fit.circle.center.y(), -3283.3, kQuoted);
    EXPECT_NEAR(fit.circle.radius, 3283.3, kQuoted);
  }
}

TEST(Circle2WExample, TheOptimumIsAStationaryPointBetterThanTheStart) {
  const Circle2Fit cl = fit_circle_chernov_lesort(w_example());
  ASSERT_TRUE(cl.summary.ok());
  const Circle2Fit start = fit_circle_hyper(w_example());
  ASSERT_TRUE(start.summary.ok());
  EXPECT_GT(start.circle.center.y(), 0.0);  // the algebraic start is above the points
  EXPECT_LT(geometric_cost(w_example(), cl.circle), geometric_cost(w_example(), start.circle));
  // Perturbing the optimum by 1e-3 of R in any parameter must not lower the cost.
  const double f = geometric_cost(w_example(), cl.circle);
  for (int k = 0; k < 3; ++k) {
    for (const double sign : {-1.0, 1.0}) {
      Circle2 c = cl.circle;
      const double h = sign * 1e-3 * c.radius;
      if (k < 2)
        c.center[k] += h;
      else
        c.radius += h;
      EXPECT_GE(geometric_cost(w_example(), c), f);
    }
  }
}

// lm and trust-region move along the runaway direction from the start above the points. They
// must either reach the true optimum or say they did not: a huge circle labelled ok is the bug.
TEST(Circle2WExample, PlainGeometricFitsNeverReturnARunawayCircleAsOk) {
  for (const Circle2Start start :
       {Circle2Start::hyper, Circle2Start::taubin, Circle2Start::kasa, Circle2Start::pratt}) {
    SCOPED_TRACE(static_cast<int>(start));
    const Circle2Fit fits[] = {fit_circle_lm(w_example(), {.start = start}),
                               fit_circle_trust_region(w_example(), {.start = start})};
    for (const Circle2Fit& fit : fits) {
      if (fit.summary.status == FitStatus::ok) {
        EXPECT_NEAR(fit.circle.center.y(), -3283.3, kQuoted);
        EXPECT_NEAR(fit.circle.radius, 3283.3, kQuoted);
      } else {
        EXPECT_TRUE(fit.summary.status == FitStatus::degenerate_input ||
                    fit.summary.status == FitStatus::numerical_failure)
            << fit.summary.message;
        EXPECT_FALSE(fit.summary.output_written);
      }
    }
  }
}

// The same five points in a tilted plane in space: geometric3d's start (projected:hyper) lies
// above them and the fit (then Ceres LM) ran away to R ≈ 1e6, labelled ok (adversarial corpus); it
// now retries from the Chernov–Lesort fit in the plane.
TEST(Circle2WExample, Geometric3dFindsTheOptimumInATiltedPlane) {
  const Eigen::Matrix3d Q =
      Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(4, -7, 11);
  const Eigen::Matrix2Xd w = w_example();
  Eigen::Matrix3Xd p(3, w.cols());
  for (Eigen::Index i = 0; i < w.cols(); ++i)
    p.col(i) = Q * Eigen::Vector3d(w(0, i), w(1, i), 0) + t;
  const Circle3Fit fit = fit_circle3_geometric3d(p);
  ASSERT_EQ(fit.summary.status, FitStatus::ok) << fit.summary.message;
  EXPECT_NEAR((fit.circle.center - (Q * Eigen::Vector3d(0, -3283.3, 0) + t)).norm(), 0.0, kQuoted);
  EXPECT_NEAR(fit.circle.radius, 3283.3, kQuoted);
}

// Kåsa and Thomas–Chan solve a 2×2 system by Cramer's rule; on points collinear up to rounding
// the determinant is rounding noise and gave a finite, meaningless circle labelled ok.
TEST(Circle2Degenerate, CramerFitsRejectPointsCollinearToRounding) {
  Eigen::Matrix2Xd p(2, 20);
  const Eigen::Vector2d d(std::cos(0.3), std::sin(0.3));
  for (int i = 0; i < 20; ++i) p.col(i) = Eigen::Vector2d(3, 4) + (-1.0 + i / 9.5) * d;
  Eigen::Matrix2Xd pair(2, 3);
  pair << 1, 1, 4,  //
      2, 2, 6;
  for (const auto* name : {"kasa", "thomas"}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(find_circle2_method(name)->fit(p).summary.status, FitStatus::degenerate_input);
    EXPECT_EQ(find_circle2_method(name)->fit(pair).summary.status, FitStatus::degenerate_input);
  }
}

}  // namespace
}  // namespace arcid
