// Options are a checked contract: every options struct's validate() accepts its defaults, and a
// fitter given an out-of-range field returns invalid_options with no output, whatever the data.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "arcid/fitters/axis/bcls.hpp"
#include "arcid/fitters/axis/geometric_axis.hpp"
#include "arcid/fitters/axis/mfha.hpp"
#include "arcid/fitters/axis/two_axis_fit.hpp"
#include "arcid/fitters/circle2/chernov_lesort.hpp"
#include "arcid/fitters/circle2/hyper.hpp"
#include "arcid/fitters/circle2/karimaki.hpp"
#include "arcid/fitters/circle2/kasa.hpp"
#include "arcid/fitters/circle2/landau.hpp"
#include "arcid/fitters/circle2/lm.hpp"
#include "arcid/fitters/circle2/pratt.hpp"
#include "arcid/fitters/circle2/riemann.hpp"
#include "arcid/fitters/circle2/taubin.hpp"
#include "arcid/fitters/circle2/thomas.hpp"
#include "arcid/fitters/circle2/trust_region.hpp"
#include "arcid/fitters/circle3/constrained.hpp"
#include "arcid/fitters/circle3/geometric3d.hpp"
#include "arcid/fitters/circle3/projected.hpp"
#include "arcid/fitters/plane/lm.hpp"
#include "arcid/fitters/plane/svd.hpp"
#include "arcid/fitters/plane/tsvd_gn.hpp"
#include "arcid/fitters/two_axis_identification.hpp"
#include "arcs.hpp"
#include "arcs3.hpp"

namespace arcid {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

Eigen::Matrix2Xd arc() {
  return test::add_noise(test::arc_points(Circle2{{1, 2}, 1.0}, 0.3, pi / 2, 20), 0.01,
                         test::seed_for("options-arc"));
}

Eigen::Matrix3Xd arc3(double phase = 0.2) {
  const Circle3 c{{1, 2, 3}, Eigen::Vector3d(1, 1, 1).normalized(), 2.0};
  return test::add_noise(test::arc3_points(c, phase, pi / 2, 30), 0.01,
                         test::seed_for("options-arc3"));
}

template <typename Fit>
void expect_invalid(const Fit& fit, const std::string& what) {
  EXPECT_EQ(fit.summary.status, FitStatus::invalid_options) << what << ": " << fit.summary.message;
  EXPECT_FALSE(fit.summary.output_written) << what;
  EXPECT_FALSE(fit.summary.message.empty()) << what;
}

void expect_invalid_circle(const Circle2Fit& fit, const std::string& what) {
  expect_invalid(fit, what);
  EXPECT_TRUE(std::isnan(fit.circle.radius)) << what;
}

TEST(OptionsValidation, DefaultsAreValid) {
  EXPECT_FALSE(Circle2HyperOptions{}.validate());
  EXPECT_FALSE(Circle2KasaOptions{}.validate());
  EXPECT_FALSE(Circle2KarimakiOptions{}.validate());
  EXPECT_FALSE(Circle2LandauOptions{}.validate());
  EXPECT_FALSE(Circle2PrattOptions{}.validate());
  EXPECT_FALSE(Circle2RiemannOptions{}.validate());
  EXPECT_FALSE(Circle2LmOptions{}.validate());
  EXPECT_FALSE(Circle2TrustRegionOptions{}.validate());
  EXPECT_FALSE(Circle2ChernovLesortOptions{}.validate());
  EXPECT_FALSE(Circle2ThomasOptions{}.validate());
  EXPECT_FALSE(Circle2TaubinOptions{}.validate());
  EXPECT_FALSE(PlaneSvdOptions{}.validate());
  EXPECT_FALSE(PlaneLmOptions{}.validate());
  EXPECT_FALSE(PlaneTsvdGnOptions{}.validate());
  EXPECT_FALSE(Circle3ConstrainedOptions{}.validate());
  EXPECT_FALSE(Circle3ProjectedOptions{}.validate());
  EXPECT_FALSE(Circle3Geometric3dOptions{}.validate());
  EXPECT_FALSE(TwoAxisOptions{}.validate());
  EXPECT_FALSE(AxisBclsOptions{}.validate());
  EXPECT_FALSE(AxisGeometricOptions{}.validate());
  EXPECT_FALSE(AxisMfhaOptions{}.validate());
  EXPECT_FALSE(AxisTwoAxisOptions{}.validate());
}

// max_iterations = -1 used to be ignored by lm, to stop landau at once and to make trust-region
// report a numerical failure: now all three say the same.
TEST(OptionsValidation, NegativeIterationCapIsInvalidForEveryIterativeCircleFit) {
  const Eigen::Matrix2Xd p = arc();
  ASSERT_TRUE(fit_circle_lm(p).summary.ok());
  ASSERT_TRUE(fit_circle_landau(p).summary.ok());
  ASSERT_TRUE(fit_circle_trust_region(p).summary.ok());
  ASSERT_TRUE(fit_circle_chernov_lesort(p).summary.ok());
  for (const int cap : {-1, 0}) {
    const std::string c = " max_iterations " + std::to_string(cap);
    expect_invalid_circle(fit_circle_lm(p, {.max_iterations = cap}), "lm" + c);
    expect_invalid_circle(fit_circle_landau(p, {.max_iterations = cap}), "landau" + c);
    expect_invalid_circle(fit_circle_trust_region(p, {.max_iterations = cap}), "trust-region" + c);
    expect_invalid_circle(fit_circle_chernov_lesort(p, {.max_iterations = cap}),
                          "chernov-lesort" + c);
  }
}

TEST(OptionsValidation, NonFiniteOrNegativeTolerancesAreInvalid) {
  const Eigen::Matrix2Xd p = arc();
  for (const double tol : {-1e-12, nan, inf}) {
    const std::string t = " gradient_tolerance " + std::to_string(tol);
    expect_invalid_circle(fit_circle_lm(p, {.gradient_tolerance = tol}), "lm" + t);
    expect_invalid_circle(fit_circle_landau(p, {.gradient_tolerance = tol}), "landau" + t);
    expect_invalid_circle(fit_circle_trust_region(p, {.gradient_tolerance = tol}),
                          "trust-region" + t);
    expect_invalid_circle(fit_circle_chernov_lesort(p, {.gradient_tolerance = tol}),
                          "chernov-lesort" + t);
  }
  // λ ≤ 0 and NaN are documented to start at the floor (test_fit_termination.cpp); +∞ is not.
  expect_invalid_circle(fit_circle_lm(p, {.initial_lambda = inf}), "lm initial_lambda");
  expect_invalid_circle(fit_circle_chernov_lesort(p, {.initial_lambda = inf}),
                        "chernov-lesort initial_lambda");
}

TEST(OptionsValidation, AlgebraicFitParametersAreChecked) {
  const Eigen::Matrix2Xd p = arc();
  for (const double sigma : {0.0, -0.1, inf}) {
    Circle2KarimakiOptions o;
    o.noise_sigma = sigma;
    expect_invalid_circle(fit_circle_karimaki(p, o), "karimaki noise_sigma");
  }
  Circle2KarimakiOptions given;
  given.noise_sigma = 0.01;
  EXPECT_TRUE(fit_circle_karimaki(p, given).summary.ok());
  for (const double z : {0.0, -1.0, nan, inf}) {
    expect_invalid_circle(fit_circle_riemann(p, {.mean_square_radius = z}),
                          "riemann mean_square_radius");
  }
  EXPECT_TRUE(fit_circle_riemann(p, {.mean_square_radius = 1.0}).summary.ok());
}

// Options are checked before the points: bad options on bad data still say invalid_options.
TEST(OptionsValidation, OptionsAreCheckedBeforeTheData) {
  const Eigen::Matrix2Xd two = Eigen::Matrix2Xd::Zero(2, 2);
  expect_invalid_circle(fit_circle_lm(two, {.max_iterations = -1}), "lm on 2 points");
  EXPECT_EQ(fit_circle_lm(two).summary.status, FitStatus::too_few_points);
}

TEST(OptionsValidation, PlaneFitsCheckTheirOptions) {
  const Eigen::Matrix3Xd p = arc3();
  ASSERT_TRUE(fit_plane_lm(p).summary.ok());
  ASSERT_TRUE(fit_plane_tsvd_gn(p).summary.ok());
  expect_invalid(fit_plane_lm(p, {.max_iterations = -1}), "plane lm");
  expect_invalid(fit_plane_tsvd_gn(p, {.max_iterations = -1}), "plane tsvd-gn");
  for (const double t : {-1e-8, 1.0, nan}) {
    expect_invalid(fit_plane_tsvd_gn(p, {.relative_threshold = t}), "tsvd-gn relative_threshold");
  }
  EXPECT_TRUE(std::isnan(fit_plane_lm(p, {.max_iterations = -1}).plane.offset));
}

TEST(OptionsValidation, CircleFitsInSpaceCheckTheirOptions) {
  const Eigen::Matrix3Xd p = arc3();
  ASSERT_TRUE(fit_circle3_constrained(p).summary.ok());
  ASSERT_TRUE(fit_circle3_geometric3d(p).summary.ok());
  expect_invalid(fit_circle3_constrained(p, {.max_iterations = -1}), "constrained");
  expect_invalid(fit_circle3_geometric3d(p, {.max_iterations = 0}), "geometric3d");
  EXPECT_TRUE(std::isnan(fit_circle3_constrained(p, {.max_iterations = -1}).circle.radius));
}

TEST(OptionsValidation, TwoAxisIdentificationChecksItsOptions) {
  const Eigen::Matrix3Xd dp = arc3(0.2);
  const Eigen::Matrix3Xd ie = arc3(1.0);
  TwoAxisOptions bad_step;
  bad_step.relative_step = 0.0;
  EXPECT_EQ(identify_two_axes(dp, ie, bad_step).summary.status, FitStatus::invalid_options);
  TwoAxisOptions bad_index;
  bad_index.neutral_index = -2;
  EXPECT_EQ(identify_two_axes(dp, ie, bad_index).summary.status, FitStatus::invalid_options);
  TwoAxisOptions bad_tolerance;
  bad_tolerance.parallel_tolerance = nan;
  EXPECT_EQ(identify_two_axes(dp, ie, bad_tolerance).summary.status, FitStatus::invalid_options);
}

}  // namespace
}  // namespace arcid
