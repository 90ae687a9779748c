// Termination of every iterative fitter: an iteration cap that is honoured and reported,
// a damping parameter that can neither underflow to 0 nor grow without bound, and a status for
// every exit.
#include <gtest/gtest.h>

#include <limits>
#include <numbers>

#include "arcid/fitters/circle2/chernov_lesort.hpp"
#include "arcid/fitters/circle2/landau.hpp"
#include "arcid/fitters/circle2/lm.hpp"
#include "arcid/fitters/circle2/trust_region.hpp"
#include "arcid/fitters/circle3/constrained.hpp"
#include "arcid/fitters/circle3/geometric3d.hpp"
#include "arcid/fitters/plane/lm.hpp"
#include "arcid/fitters/plane/tsvd_gn.hpp"
#include "arcs.hpp"
#include "arcs3.hpp"

namespace arcid {
namespace {

constexpr double pi = std::numbers::pi;

Eigen::Matrix2Xd noisy_arc() {
  return test::add_noise(test::arc_points(Circle2{{1, 2}, 1.0}, 0.3, pi / 3, 20), 0.05,
                         test::seed_for("termination-arc"));
}

Eigen::Matrix3Xd noisy_arc3() {
  const Circle3 c{{1, 2, 3}, Eigen::Vector3d(1, 1, 1).normalized(), 2.0};
  return test::add_noise(test::arc3_points(c, 0.2, pi / 2, 30), 0.05,
                         test::seed_for("termination-arc3"));
}

// The λ schedule ×0.004 per accepted step: without a floor λ = 1e-300 reaches 0 after a few
// accepted steps (and the default 0.01 after ~134), and the ×10 retries after the next rejected
// step would then never end. With the gradient test off (tolerance 0) the fit can only stop when
// no step lowers F, i.e. after rejections.
TEST(FitTermination, DampingCannotUnderflowIntoAnEndlessRetryLoop) {
  const Eigen::Matrix2Xd p = noisy_arc();
  const Circle2Fit reference = fit_circle_lm(p);
  ASSERT_TRUE(reference.summary.ok());
  const Circle2Fit lm = fit_circle_lm(
      p, {.max_iterations = 100000, .gradient_tolerance = 0.0, .initial_lambda = 1e-300});
  const Circle2Fit cl = fit_circle_chernov_lesort(
      p, {.max_iterations = 100000, .gradient_tolerance = 0.0, .initial_lambda = 1e-300});
  for (const Circle2Fit& fit : {lm, cl}) {
    ASSERT_EQ(fit.summary.status, FitStatus::ok) << fit.summary.message;
    EXPECT_LT(fit.summary.iterations, 1000);  // stopped by rejection, long before the cap
    // Both minimise the same F: the same circle to the accuracy the default stop gives (1e-9).
    EXPECT_NEAR((fit.circle.center - reference.circle.center).norm(), 0.0, 1e-8);
    EXPECT_NEAR(fit.circle.radius, reference.circle.radius, 1e-8);
  }
}

// λ = 0 (or NaN) from the options: ×10 keeps it 0, so the first rejected step would retry
// forever; it starts at the floor instead and gives the default fit.
TEST(FitTermination, ANonPositiveInitialDampingStillTerminates) {
  const Eigen::Matrix2Xd p = noisy_arc();
  const Circle2Fit reference = fit_circle_lm(p);
  for (const double lambda : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    SCOPED_TRACE(lambda);
    const Circle2Fit lm = fit_circle_lm(p, {.gradient_tolerance = 0.0, .initial_lambda = lambda});
    const Circle2Fit cl =
        fit_circle_chernov_lesort(p, {.gradient_tolerance = 0.0, .initial_lambda = lambda});
    for (const Circle2Fit& fit : {lm, cl}) {
      ASSERT_EQ(fit.summary.status, FitStatus::ok) << fit.summary.message;
      EXPECT_NEAR((fit.circle.center - reference.circle.center).norm(), 0.0, 1e-8);
    }
  }
}

TEST(FitTermination, ChernovLesortHonoursItsIterationCap) {
  const Circle2Fit fit = fit_circle_chernov_lesort(noisy_arc(), {.max_iterations = 1});
  EXPECT_EQ(fit.summary.status, FitStatus::max_iterations) << fit.summary.message;
  EXPECT_EQ(fit.summary.iterations, 1);
  EXPECT_TRUE(fit.summary.output_written);
  EXPECT_TRUE(fit.circle.center.allFinite());
  EXPECT_GT(fit.circle.radius, 0.0);
}

TEST(FitTermination, LandauAndTrustRegionReportTheirCap) {
  const Eigen::Matrix2Xd p = noisy_arc();
  const Circle2Fit landau = fit_circle_landau(p, {.max_iterations = 3});
  const Circle2Fit tr = fit_circle_trust_region(p, {.max_iterations = 1});
  for (const Circle2Fit& fit : {landau, tr}) {
    EXPECT_EQ(fit.summary.status, FitStatus::max_iterations) << fit.summary.message;
    EXPECT_TRUE(fit.circle.center.allFinite());
  }
}

TEST(FitTermination, PlaneFitsHonourTheirIterationCap) {
  const Eigen::Matrix3Xd p = noisy_arc3();
  const PlaneFit lm = fit_plane_lm(p, {.max_iterations = 1});
  const PlaneFit gn = fit_plane_tsvd_gn(p, {.max_iterations = 1});
  for (const PlaneFit& fit : {lm, gn}) {
    EXPECT_EQ(fit.summary.status, FitStatus::max_iterations) << fit.summary.message;
    EXPECT_EQ(fit.summary.iterations, 1);
    EXPECT_TRUE(fit.plane.normal.allFinite());
  }
}

TEST(FitTermination, CircleFitsInSpaceHonourTheirIterationCap) {
  const Eigen::Matrix3Xd p = noisy_arc3();
  const Circle3Fit constrained = fit_circle3_constrained(p, {.max_iterations = 1});
  const Circle3Fit geometric = fit_circle3_geometric3d(p, {.max_iterations = 1});
  for (const Circle3Fit& fit : {constrained, geometric}) {
    EXPECT_EQ(fit.summary.status, FitStatus::max_iterations) << fit.summary.message;
    EXPECT_LE(fit.summary.iterations, 1);
    EXPECT_TRUE(fit.circle.center.allFinite());
    EXPECT_GT(fit.circle.radius, 0.0);
  }
}

}  // namespace
}  // namespace arcid
