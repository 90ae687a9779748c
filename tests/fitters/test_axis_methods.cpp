// The joint-axis family (axis_method.hpp): exact recovery by every method in any pose, with and
// without a moving proximal segment; the sign and reference-point rules; the two-axis fit on a
// combined motion; identities between methods; the bias of gl and its removal by bcls (seeded
// Monte Carlo); the options' checked ranges and what in-range values do; and the status of every
// method on bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/random/mersenne_twister.hpp>
#include <boost/random/normal_distribution.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include "arcid/core/lines.hpp"
#include "arcid/core/units.hpp"
#include "arcid/fitters/axis/arc.hpp"
#include "arcid/fitters/axis/bcls.hpp"
#include "arcid/fitters/axis/geometric_axis.hpp"
#include "arcid/fitters/axis/gl.hpp"
#include "arcid/fitters/axis/mfha.hpp"
#include "arcid/fitters/axis/two_axis_fit.hpp"
#include "arcid/fitters/axis_method.hpp"
#include "arcid/fitters/circle3/geometric3d.hpp"
#include "arcid/fitters/circle3/projected.hpp"
#include "arcid/fitters/plane/lm.hpp"
#include "arcid/fitters/plane/svd.hpp"
#include "arcid/generators/hinge_markers.hpp"

namespace arcid {
namespace {

using std::numbers::pi;

// Exact data: coordinates ~300 mm carry rounding ~1e-13 mm; a 60° arc's conditioning and the
// pose fits amplify it by ≲ 10², so 1e-9 (radians, and of the cluster size) leaves a margin of
// ~1000.
constexpr double kExact = 1e-9;

double spread(const MarkerTrajectories& t) {
  const Eigen::Vector3d mean = t.positions.rowwise().mean();
  return std::sqrt((t.positions.colwise() - mean).colwise().squaredNorm().mean());
}

// Distance of the reported point from the true axis's point nearest the same reference.
double point_error(const Axis3& fitted, const Axis3& truth, const Eigen::Vector3d& reference) {
  const Eigen::Vector3d d = truth.direction.normalized();
  const Eigen::Vector3d expected = truth.point + d * d.dot(reference - truth.point);
  return (fitted.point - expected).norm();
}

// An arc of the distal segment with the proximal segment moving, and the proximal markers.
struct MovingArc {
  gen::HingeScene scene = gen::ankle_scene();
  MarkerTrajectories distal, proximal;
};
MovingArc moving_arc(double first_deg, double span_deg, int frames) {
  MovingArc a;
  gen::move_proximal(a.scene);
  a.distal = gen::distal_trajectories(
      a.scene,
      gen::arc_angles(first_deg * kRadiansPerDegree, span_deg * kRadiansPerDegree, frames));
  a.proximal = gen::proximal_trajectories(a.scene, frames);
  return a;
}

bool is_arc(const AxisMethod& m) { return m.name.starts_with("arc:"); }

struct Case {
  const char* name;
  bool moving_proximal;
};

class ExactRecovery : public ::testing::TestWithParam<Case> {};

TEST_P(ExactRecovery, EveryMethodRecoversTheAxis) {
  gen::HingeScene scene = gen::ankle_scene();
  if (GetParam().moving_proximal) gen::move_proximal(scene);
  const auto angles = gen::arc_angles(-20 * kRadiansPerDegree, 40 * kRadiansPerDegree, 20);
  const MarkerTrajectories distal = gen::distal_trajectories(scene, angles);
  const MarkerTrajectories proximal = gen::proximal_trajectories(scene, 20);
  const Axis3 truth = gen::lab_axis(scene, scene.axis);
  const Eigen::Vector3d reference(150.0, -40.0, 260.0);
  const double size = spread(distal);
  AxisInput input{.distal = &distal,
                  .proximal = GetParam().moving_proximal ? &proximal : nullptr,
                  .reference = reference};
  for (const AxisMethod& m : axis_methods()) {
    if (m.axes != 1) continue;
    SCOPED_TRACE(m.name);
    const AxisFit fit = m.fit(input);
    ASSERT_TRUE(fit.summary.ok()) << fit.summary.message;
    EXPECT_LE(angle_between_lines(fit.axis.direction, truth.direction), kExact);
    EXPECT_LE(point_error(fit.axis, truth, reference), kExact * size);
    // Right-hand rule: the angles increase, so the direction is the truth's.
    EXPECT_GT(fit.axis.direction.dot(truth.direction), 0.0);
    EXPECT_NEAR(fit.axis.direction.norm(), 1.0, 1e-15);
    if (const double h = fit.diagnostic("hinge_index"); !std::isnan(h)) {
      EXPECT_GE(h, 0.0);  // a perfect hinge: rounding only
      EXPECT_LT(h, 1e-12);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AxisMethods, ExactRecovery,
                         ::testing::Values(Case{"static", false}, Case{"moving", true}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(AxisMethods, DefaultReferenceIsTheDistalCentroidAndSignFollowsTheMotion) {
  const gen::HingeScene scene = gen::ankle_scene();
  const auto forward = gen::arc_angles(0.0, 50 * kRadiansPerDegree, 12);
  auto backward = forward;
  std::reverse(backward.begin(), backward.end());
  const MarkerTrajectories a = gen::distal_trajectories(scene, forward);
  const MarkerTrajectories b = gen::distal_trajectories(scene, backward);
  const Eigen::Vector3d centroid = a.positions.rowwise().mean();  // every marker in every frame
  for (const char* name : {"gl", "sara", "mfha", "arc:svd+geometric3d"}) {
    SCOPED_TRACE(name);
    const AxisMethod& m = *find_axis_method(name);
    const AxisFit fa = m.fit({.distal = &a});
    const AxisFit fb = m.fit({.distal = &b});
    EXPECT_LE(point_error(fa.axis, scene.axis, centroid), kExact * spread(a));
    EXPECT_GT(fa.axis.direction.dot(scene.axis.direction), 0.0);
    EXPECT_LT(fb.axis.direction.dot(scene.axis.direction), 0.0);
  }
}

TEST(AxisMethods, TwoAxisRecoversBothAxesFromACombinedMotion) {
  for (const bool moving : {false, true}) {
    SCOPED_TRACE(moving ? "moving proximal" : "static proximal");
    gen::HingeScene scene = gen::ankle_scene();
    if (moving) gen::move_proximal(scene);
    std::vector<Eigen::Vector2d> angles;
    for (int k = 0; k < 40; ++k) {  // ~2 cycles of circumduction, both joints through zero
      const double t = 2 * pi * 2.0 * k / 40;
      angles.emplace_back(25 * kRadiansPerDegree * std::sin(t),
                          15 * kRadiansPerDegree * std::sin(1.5 * t + 0.4) -
                              15 * kRadiansPerDegree * std::sin(0.4));
    }
    const MarkerTrajectories distal = gen::distal_trajectories(scene, angles, true);
    const MarkerTrajectories proximal = gen::proximal_trajectories(scene, 40);
    const Eigen::Vector3d reference(150.0, -40.0, 260.0);
    const AxisFit fit = find_axis_method("two-axis")
                            ->fit({.distal = &distal,
                                   .proximal = moving ? &proximal : nullptr,
                                   .reference = reference});
    ASSERT_TRUE(fit.summary.ok()) << fit.summary.message;
    ASSERT_TRUE(fit.second.has_value());
    const Axis3 first = gen::lab_axis(scene, scene.axis),
                second = gen::lab_axis(scene, scene.second);
    const double size = spread(distal);
    EXPECT_LE(angle_between_lines(fit.axis.direction, first.direction), kExact);
    EXPECT_LE(point_error(fit.axis, first, reference), kExact * size);
    EXPECT_LE(angle_between_lines(fit.second->axis.direction, second.direction), kExact);
    EXPECT_LE(point_error(fit.second->axis, second, reference), kExact * size);
    EXPECT_LE(fit.rms_residual, kExact * size);
    // The D-H row: a is the common normal's length, α the angle between the axes (up to sign).
    const CommonNormal cn = common_normal(first, second);
    EXPECT_NEAR(fit.second->dh.a, cn.distance, kExact * size);
    EXPECT_NEAR(std::abs(std::sin(fit.second->dh.alpha)), std::sin(cn.angle), kExact);
  }
}

// The iteration cap is reported, not passed off as convergence: on noisy data 2 iterations per
// start cannot meet the tolerances, the default budget does.
TEST(AxisMethods, TwoAxisSaysWhenItHitsTheIterationCap) {
  const gen::HingeScene scene = gen::ankle_scene();
  std::vector<Eigen::Vector2d> angles;
  for (int k = 0; k < 40; ++k) {
    const double t = 2 * pi * 2.0 * k / 40;
    angles.emplace_back(25 * kRadiansPerDegree * std::sin(t),
                        15 * kRadiansPerDegree * std::sin(1.5 * t + 0.4));
  }
  MarkerTrajectories distal = gen::distal_trajectories(scene, angles, true);
  boost::random::mt19937_64 engine(3);
  boost::random::normal_distribution<double> normal(0.0, 0.4);
  for (Eigen::Index i = 0; i < distal.positions.size(); ++i) {
    distal.positions.data()[i] += normal(engine);
  }
  for (const int cap : {1, 2}) {  // 1: the smallest valid cap
    const AxisFit capped = fit_axis_two_axis({.distal = &distal}, {.max_iterations = cap});
    EXPECT_EQ(capped.summary.status, FitStatus::max_iterations) << cap;
    ASSERT_TRUE(capped.second.has_value());  // the best estimate so far is still reported
  }
  const AxisFit full = fit_axis_two_axis({.distal = &distal});
  EXPECT_EQ(full.summary.status, FitStatus::ok) << full.summary.message;
  EXPECT_LT(full.summary.iterations, 5 * 500);
}

TEST(AxisMethods, TwoAxisNeedsBothJointsToMove) {
  const gen::HingeScene scene = gen::ankle_scene();
  const MarkerTrajectories distal =
      gen::distal_trajectories(scene, gen::arc_angles(0.0, 40 * kRadiansPerDegree, 20), true);
  EXPECT_EQ(find_axis_method("two-axis")->fit({.distal = &distal}).summary.status,
            FitStatus::degenerate_input);
}

// --- identities ---------------------------------------------------------------------------

Eigen::Matrix3Xd noisy_arc(double sigma, bool in_plane_only, std::uint64_t seed) {
  boost::random::mt19937_64 engine(seed);
  boost::random::normal_distribution<double> normal(0.0, sigma);
  const Eigen::Matrix3d Q =
      Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, -2, 3).normalized()).toRotationMatrix();
  Eigen::Matrix3Xd p(3, 25);
  for (int i = 0; i < 25; ++i) {
    const double t = 0.3 + 1.2 * i / 24;
    Eigen::Vector3d q(80.0 * std::cos(t) + normal(engine), 80.0 * std::sin(t) + normal(engine),
                      in_plane_only ? 0.0 : normal(engine));
    p.col(i) = Q * q + Eigen::Vector3d(100, -200, 50);
  }
  return p;
}

MarkerTrajectories one_marker(const Eigen::Matrix3Xd& p) {
  MarkerTrajectories t;
  t.names = {"M"};
  t.positions = p;
  return t;
}

TEST(AxisIdentities, GlWithOneMarkerIsThePlaneNormalAndTheKasaCentre) {
  // Full 3-D noise: the direction is the svd plane's normal (the same scatter's eigenvector).
  const Eigen::Matrix3Xd p = noisy_arc(0.5, false, 11);
  const MarkerTrajectories t = one_marker(p);
  const AxisFit gl = fit_axis_gl({.distal = &t});
  ASSERT_TRUE(gl.summary.ok());
  const PlaneFit plane = fit_plane_svd(p);
  EXPECT_LE(angle_between_lines(gl.axis.direction, plane.plane.normal), 1e-12);
  // In-plane noise (coplanar points): the centre is projected:kasa's, biased alike (not the
  // truth). Both are exact solutions of the same normal equations: agreement to ~1e-12 of 80 mm.
  const Eigen::Matrix3Xd q = noisy_arc(2.0, true, 12);
  const MarkerTrajectories tq = one_marker(q);
  const Eigen::Vector3d reference = q.rowwise().mean();
  const AxisFit glq = fit_axis_gl({.distal = &tq, .reference = reference});
  const Circle3Fit kasa = fit_circle3_projected(q, find_circle2_method("kasa")->fit);
  ASSERT_TRUE(kasa.summary.ok());
  EXPECT_LE(point_error(glq.axis, {kasa.circle.center, kasa.circle.normal}, reference), 1e-9);
  EXPECT_GT((kasa.circle.center - Eigen::Vector3d(100, -200, 50)).norm(), 0.1);  // biased
}

TEST(AxisIdentities, MfhaEqualsSaraDirectionForTwoFrames) {
  const gen::HingeScene scene = gen::ankle_scene();
  MarkerTrajectories t =
      gen::distal_trajectories(scene, gen::arc_angles(0.0, 30 * kRadiansPerDegree, 2));
  boost::random::mt19937_64 engine(5);
  boost::random::normal_distribution<double> normal(0.0, 0.5);
  for (Eigen::Index i = 0; i < t.positions.size(); ++i) t.positions.data()[i] += normal(engine);
  const AxisFit sara = find_axis_method("sara")->fit({.distal = &t});
  const AxisFit mfha = find_axis_method("mfha")->fit({.distal = &t});
  ASSERT_TRUE(sara.summary.ok());
  ASSERT_TRUE(mfha.summary.ok());
  EXPECT_GT(angle_between_lines(sara.axis.direction, scene.axis.direction), 1e-4);  // noisy
  EXPECT_LE(angle_between_lines(sara.axis.direction, mfha.axis.direction), 1e-12);
  EXPECT_LE((sara.axis.point - mfha.axis.point).norm(), 1e-9 * spread(t));
}

// att's rows are sara's left-multiplied by R1_kᵀ, an orthogonal matrix per frame: AᵀA, Aᵀb and
// the singular values are unchanged, so both give the same axis for any poses
// (docs/axis-methods.md), here with noise on both clusters and a moving shank; only rounding
// separates them.
TEST(AxisIdentities, AttEqualsSaraForAnyPoses) {
  auto [scene, distal, proximal] = moving_arc(-10, 40, 20);
  boost::random::mt19937_64 engine(8);
  boost::random::normal_distribution<double> normal(0.0, 0.5);
  for (MarkerTrajectories* t : {&distal, &proximal}) {
    for (Eigen::Index i = 0; i < t->positions.size(); ++i) t->positions.data()[i] += normal(engine);
  }
  const AxisInput input{.distal = &distal, .proximal = &proximal};
  const AxisFit sara = find_axis_method("sara")->fit(input);
  const AxisFit att = find_axis_method("att")->fit(input);
  ASSERT_TRUE(sara.summary.ok());
  ASSERT_TRUE(att.summary.ok());
  const Axis3 truth = gen::lab_axis(scene, scene.axis);
  EXPECT_GT(angle_between_lines(sara.axis.direction, truth.direction), 1e-4);  // noisy
  EXPECT_LE(angle_between_lines(sara.axis.direction, att.axis.direction), 1e-12);
  EXPECT_LE((sara.axis.point - att.axis.point).norm(), 1e-9 * spread(distal));
}

TEST(AxisIdentities, GeometricAxisWithOneMarkerIsGeometric3d) {
  const Eigen::Matrix3Xd p = noisy_arc(0.5, false, 21);
  const MarkerTrajectories t = one_marker(p);
  const AxisFit geo = find_axis_method("geometric-axis")->fit({.distal = &t});
  const AxisFit arc = find_axis_method("arc:svd+geometric3d")->fit({.distal = &t});
  ASSERT_TRUE(geo.summary.ok());
  ASSERT_TRUE(arc.summary.ok());
  // Two minimisations of the same cost from different starts, each stopped at ~1e-14
  // (normalized): the minimiser agrees to ~1e-7 of the 80 mm radius at worst.
  EXPECT_LE(angle_between_lines(geo.axis.direction, arc.axis.direction), 1e-8);
  EXPECT_LE((geo.axis.point - arc.axis.point).norm(), 1e-8 * 80.0);
  EXPECT_NEAR(geo.diagnostic("rms_distance"), arc.diagnostic("rms_distance"), 1e-10);
}

// --- gl's bias and bcls -------------------------------------------------------------------

TEST(AxisStatistics, BclsRemovesTheFirstOrderBiasOfGlOnAShortArc) {
  // One marker, radius 60 mm, 40° arc, 30 points, σ = 0.5 mm on every coordinate, 2000 seeded
  // trials. The signed radial error of the centre is e = (ĉ − c)·u, u the unit vector from the
  // centre to the arc's midpoint. gl's centre is pulled towards the arc (e > 0) by a bias of
  // order σ² that grows as the arc shortens; bcls removes its first-order part. What is left is
  // of higher order: measured −0.37 ± 0.11 mm here against gl's +8.3 ± 0.08 mm, so the check is a
  // tenfold reduction, not "no bias at all", which 2000 trials can resolve as false.
  constexpr int kTrials = 2000;
  const double R = 60.0, phi = 40 * kRadiansPerDegree, sigma = 0.5;
  boost::random::mt19937_64 engine(20261217);
  boost::random::normal_distribution<double> normal(0.0, sigma);
  const Eigen::Vector3d centre(10, 20, 30), u(std::cos(phi / 2), std::sin(phi / 2), 0);
  double sum[2] = {0, 0}, sum2[2] = {0, 0};
  for (int trial = 0; trial < kTrials; ++trial) {
    Eigen::Matrix3Xd p(3, 30);
    for (int i = 0; i < 30; ++i) {
      const double t = phi * i / 29;
      p.col(i) = centre + Eigen::Vector3d(R * std::cos(t), R * std::sin(t), 0) +
                 Eigen::Vector3d(normal(engine), normal(engine), normal(engine));
    }
    const MarkerTrajectories t = one_marker(p);
    const AxisInput input{.distal = &t, .reference = centre};
    const AxisFit fits[2] = {fit_axis_gl(input), fit_axis_bcls(input)};
    for (int k = 0; k < 2; ++k) {
      ASSERT_TRUE(fits[k].summary.ok()) << fits[k].summary.message;
      const double e = (fits[k].axis.point - centre).dot(u);
      sum[k] += e;
      sum2[k] += e * e;
    }
  }
  double mean[2], se[2];
  for (int k = 0; k < 2; ++k) {
    mean[k] = sum[k] / kTrials;
    se[k] = std::sqrt((sum2[k] / kTrials - mean[k] * mean[k]) / kTrials);
  }
  // gl: biased towards the arc by many standard errors.
  EXPECT_GT(mean[0], 20.0 * se[0]) << "gl mean " << mean[0] << " se " << se[0];
  // bcls: the bias cut at least tenfold, and resolved as such (its margin is > 3 SE).
  EXPECT_LT(std::abs(mean[1]) + 3.0 * se[1], 0.1 * mean[0])
      << "bcls mean " << mean[1] << " se " << se[1] << ", gl mean " << mean[0];
}

// --- options --------------------------------------------------------------------------------

// Out of range: invalid_options naming the field, no axis, and the input unread (no pose
// diagnostics either), even when the input itself is unusable.
void expect_invalid(const AxisFit& fit, const std::string& field) {
  EXPECT_EQ(fit.summary.status, FitStatus::invalid_options) << fit.summary.message;
  EXPECT_FALSE(fit.summary.output_written);
  EXPECT_NE(fit.summary.message.find(field), std::string_view::npos) << fit.summary.message;
  EXPECT_FALSE(fit.axis.point.allFinite());
  EXPECT_FALSE(fit.axis.direction.allFinite());
  EXPECT_FALSE(fit.second.has_value());
  EXPECT_TRUE(fit.diagnostics.empty());
}

TEST(AxisOptions, OutOfRangeValuesGiveInvalidOptionsBeforeTheInputIsRead) {
  const gen::HingeScene scene = gen::ankle_scene();
  const MarkerTrajectories distal =
      gen::distal_trajectories(scene, gen::arc_angles(0.0, 40 * kRadiansPerDegree, 20));
  ASSERT_TRUE(fit_axis_bcls({.distal = &distal}).summary.ok());
  ASSERT_TRUE(fit_axis_geometric({.distal = &distal}).summary.ok());
  ASSERT_TRUE(fit_axis_mfha({.distal = &distal}).summary.ok());
  const MarkerTrajectories empty;
  for (const MarkerTrajectories* t : {&distal, &empty}) {
    SCOPED_TRACE(t == &distal ? "usable input" : "empty input");
    const AxisInput input{.distal = t};
    for (const int cap : {0, -1}) {
      SCOPED_TRACE(cap);
      expect_invalid(fit_axis_bcls(input, {.max_iterations = cap}), "max_iterations");
      expect_invalid(fit_axis_geometric(input, {.max_iterations = cap}), "max_iterations");
      expect_invalid(fit_axis_two_axis(input, {.max_iterations = cap}), "max_iterations");
    }
    for (const double tolerance : {-1e-12, kNaN}) {
      expect_invalid(fit_axis_bcls(input, {.tolerance = tolerance}), "tolerance");
    }
    // 0 and below let a pair that does not rotate in (n = 0/0); no pair rotates by more than π.
    for (const double angle :
         {0.0, -0.1, kNaN, pi + 1e-9, std::numeric_limits<double>::infinity()}) {
      SCOPED_TRACE(angle);
      expect_invalid(fit_axis_mfha(input, {.min_angle = angle}), "min_angle");
    }
  }
  // The documented ends of the ranges are valid.
  EXPECT_FALSE(AxisBclsOptions{.tolerance = 0.0}.validate());
  EXPECT_FALSE(AxisBclsOptions{.tolerance = std::numeric_limits<double>::infinity()}.validate());
  EXPECT_FALSE(AxisMfhaOptions{.min_angle = pi}.validate());
  EXPECT_FALSE(AxisMfhaOptions{.min_angle = 1e-300}.validate());
}

TEST(AxisOptions, BclsStopsAtItsIterationCapAndItsTolerance) {
  const MarkerTrajectories t = one_marker(noisy_arc(0.5, false, 31));
  const AxisFit full = fit_axis_bcls({.distal = &t});
  ASSERT_TRUE(full.summary.ok()) << full.summary.message;
  EXPECT_GT(full.summary.iterations, 1);  // noise: the first step is not the fixed point
  const AxisFit capped = fit_axis_bcls({.distal = &t}, {.max_iterations = 1});
  EXPECT_EQ(capped.summary.status, FitStatus::max_iterations);
  EXPECT_EQ(capped.summary.iterations, 1);
  ASSERT_TRUE(capped.summary.output_written);
  EXPECT_GT((capped.axis.point - full.axis.point).norm(), 0.0);
  // tolerance +∞ accepts the first step: the same iterate as the cap of 1, reported as converged.
  const AxisFit one_step =
      fit_axis_bcls({.distal = &t}, {.tolerance = std::numeric_limits<double>::infinity()});
  EXPECT_TRUE(one_step.summary.ok());
  EXPECT_EQ(one_step.summary.iterations, 1);
  EXPECT_EQ(one_step.axis.point, capped.axis.point);
}

TEST(AxisOptions, GeometricAxisStopsAtItsIterationCap) {
  const MarkerTrajectories t = one_marker(noisy_arc(0.5, false, 32));
  const AxisFit full = fit_axis_geometric({.distal = &t});
  ASSERT_TRUE(full.summary.ok()) << full.summary.message;
  EXPECT_GT(full.summary.iterations, 1);
  const AxisFit capped = fit_axis_geometric({.distal = &t}, {.max_iterations = 1});
  EXPECT_EQ(capped.summary.status, FitStatus::max_iterations) << capped.summary.message;
  EXPECT_EQ(capped.summary.iterations, 1);
  EXPECT_TRUE(capped.summary.output_written);
  EXPECT_TRUE(capped.axis.point.allFinite());
}

TEST(AxisOptions, MfhaUsesOnlyPairsRotatingByTheMinimumAngle) {
  // 12 frames evenly over 40°: pair (i, j) rotates by (j − i)·40°/11.
  const gen::HingeScene scene = gen::ankle_scene();
  auto angles = gen::arc_angles(0.0, 40 * kRadiansPerDegree, 12);
  const MarkerTrajectories distal = gen::distal_trajectories(scene, angles);
  const AxisInput input{.distal = &distal};
  EXPECT_EQ(fit_axis_mfha(input).diagnostic("pairs"), 66.0);  // every pair rotates by ≥ 1°
  // Above the largest rotation (40°) no pair is left.
  EXPECT_EQ(fit_axis_mfha(input, {.min_angle = 41 * kRadiansPerDegree}).summary.status,
            FitStatus::degenerate_input);
  // Just below it only the pair of the first and last frames: still the exact axis.
  const AxisFit widest = fit_axis_mfha(input, {.min_angle = 39 * kRadiansPerDegree});
  ASSERT_TRUE(widest.summary.ok());
  EXPECT_EQ(widest.diagnostic("pairs"), 1.0);
  EXPECT_LE(angle_between_lines(widest.axis.direction, scene.axis.direction), kExact);
  // A pause (the first two frames identical, a pair with no rotation, which has no axis) is
  // skipped by the default; with min_angle = 0 it made the whole fit numerical_failure.
  angles.insert(angles.begin(), angles.front());
  const MarkerTrajectories paused = gen::distal_trajectories(scene, angles);
  const AxisFit fit = fit_axis_mfha({.distal = &paused});
  ASSERT_TRUE(fit.summary.ok()) << fit.summary.message;
  EXPECT_EQ(fit.diagnostic("pairs"), 78.0 - 1.0);
  EXPECT_LE(angle_between_lines(fit.axis.direction, scene.axis.direction), kExact);
}

// --- bad input ----------------------------------------------------------------------------

// Options by name (docs/conventions.md §5.3): each method's listed fields, given back with their
// listed values, run the same fit bit for bit, and a field set by name acts as in code.
TEST(AxisOptions, ByNameListTheDefaultsAndActAsInCode) {
  const MovingArc a = moving_arc(-10.0, 50.0, 12);
  const AxisInput input{.distal = &a.distal, .proximal = &a.proximal};
  int with_options = 0;
  for (const AxisMethod& m : axis_methods()) {
    if (m.axes == 2) continue;  // two-axis needs both joints to move: covered below
    const ConfiguredFit<AxisFitFn> listed = fit_with_options(m, {});
    ASSERT_FALSE(listed.error) << m.name;
    std::vector<NamedOption> all;
    for (const OptionField& f : listed.fields) all.push_back({f.name, f.value});
    const ConfiguredFit<AxisFitFn> again = fit_with_options(m, all);
    ASSERT_FALSE(again.error) << m.name;
    const AxisFit plain = m.fit(input), by_name = again.fit(input);
    EXPECT_EQ(plain.summary.status, by_name.summary.status) << m.name;
    EXPECT_EQ(plain.summary.iterations, by_name.summary.iterations) << m.name;
    EXPECT_EQ(plain.axis.point, by_name.axis.point) << m.name;
    EXPECT_EQ(plain.axis.direction, by_name.axis.direction) << m.name;
    with_options += m.with_options && !is_arc(m) ? 1 : 0;
    EXPECT_EQ(static_cast<bool>(m.with_options), is_arc(m) || !listed.fields.empty()) << m.name;
  }
  EXPECT_EQ(with_options, 3);  // bcls, geometric-axis, mfha (two-axis is skipped above)
  const std::vector<NamedOption> one{{"max_iterations", std::int64_t{1}}};
  const ConfiguredFit<AxisFitFn> bcls = fit_with_options(*find_axis_method("bcls"), one);
  ASSERT_FALSE(bcls.error);
  // Noisy: on exact data bcls converges in one step, so a cap of 1 would not show.
  const MarkerTrajectories noisy = one_marker(noisy_arc(0.5, false, 31));
  const AxisFit capped = bcls.fit({.distal = &noisy});
  EXPECT_EQ(capped.summary.status, FitStatus::max_iterations);
  EXPECT_EQ(capped.axis.point, fit_axis_bcls({.distal = &noisy}, {.max_iterations = 1}).axis.point);
  const std::vector<NamedOption> loose{{"tolerance", 1e-3}};
  const ConfiguredFit<AxisFitFn> bcls_loose = fit_with_options(*find_axis_method("bcls"), loose);
  ASSERT_FALSE(bcls_loose.error);
  const AxisFit loose_fit = bcls_loose.fit({.distal = &noisy});
  EXPECT_LT(loose_fit.summary.iterations, fit_axis_bcls({.distal = &noisy}).summary.iterations);
  EXPECT_EQ(loose_fit.axis.point,
            fit_axis_bcls({.distal = &noisy}, {.tolerance = 1e-3}).axis.point);
  const ConfiguredFit<AxisFitFn> geometric =
      fit_with_options(*find_axis_method("geometric-axis"), one);
  ASSERT_FALSE(geometric.error);
  const AxisFit geometric_capped = geometric.fit({.distal = &noisy});
  EXPECT_EQ(geometric_capped.summary.status, FitStatus::max_iterations);
  EXPECT_EQ(geometric_capped.axis.point,
            fit_axis_geometric({.distal = &noisy}, {.max_iterations = 1}).axis.point);
  const ConfiguredFit<AxisFitFn> two = fit_with_options(*find_axis_method("two-axis"), one);
  ASSERT_FALSE(two.error);
  ASSERT_EQ(two.fields.size(), 1u);
  EXPECT_EQ(two.fields[0].value, OptionValue(std::int64_t{1}));
  const std::vector<NamedOption> angle{{"min_angle", 0.5}};
  const ConfiguredFit<AxisFitFn> mfha = fit_with_options(*find_axis_method("mfha"), angle);
  ASSERT_FALSE(mfha.error);
  EXPECT_EQ(mfha.fit(input).diagnostic("pairs"),
            fit_axis_mfha(input, {.min_angle = 0.5}).diagnostic("pairs"));
  const ConfiguredFit<AxisFitFn> sara = fit_with_options(*find_axis_method("sara"), one);
  ASSERT_TRUE(sara.error);
  EXPECT_EQ(sara.error->message, "method 'sara': no option 'max_iterations' (it takes none)");
}

// arc:<p>+<c> takes p's options as plane.<name> and c's as circle.<name>.
TEST(AxisOptions, ArcTakesItsTwoMethodsOptionsByPrefix) {
  const MarkerTrajectories noisy = one_marker(noisy_arc(0.5, false, 33));
  const AxisInput input{.distal = &noisy};
  const AxisMethod& arc = *find_axis_method("arc:lm+geometric3d");
  const ConfiguredFit<AxisFitFn> listed = fit_with_options(arc, {});
  ASSERT_FALSE(listed.error);
  std::vector<std::string> names;
  for (const OptionField& f : listed.fields) names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{"plane.max_iterations", "plane.column_scaling",
                                             "circle.max_iterations"}));
  const std::vector<NamedOption> capped{{"plane.column_scaling", false},
                                        {"circle.max_iterations", std::int64_t{1}}};
  const ConfiguredFit<AxisFitFn> c = fit_with_options(arc, capped);
  ASSERT_FALSE(c.error) << c.error->message;
  const AxisFit by_name = c.fit(input);
  const AxisFit in_code = fit_axis_arc(
      input, [](Points3 p) { return fit_plane_lm(p, {.column_scaling = false}); },
      [](Points3 p, const PlaneFitFn& plane) {
        return fit_circle3_geometric3d(p, {.plane_fit = plane, .max_iterations = 1});
      });
  EXPECT_EQ(by_name.summary.status, FitStatus::max_iterations);
  EXPECT_EQ(by_name.summary.status, in_code.summary.status);
  EXPECT_EQ(by_name.axis.point, in_code.axis.point);
  EXPECT_EQ(by_name.axis.direction, in_code.axis.direction);
  const std::vector<NamedOption> bare{{"max_iterations", std::int64_t{1}}};
  EXPECT_EQ(fit_with_options(arc, bare).error->message,
            "method 'arc:lm+geometric3d': no option 'max_iterations' (its options: "
            "plane.max_iterations, plane.column_scaling, circle.max_iterations)");
  const std::vector<NamedOption> wrong{{"plane.relative_threshold", 0.1}};
  EXPECT_EQ(fit_with_options(arc, wrong).error->message,
            "method 'arc:lm+geometric3d': plane method 'lm': no option 'relative_threshold' "
            "(its options: max_iterations, column_scaling)");
  const std::vector<NamedOption> choice{{"circle.start", std::string("nowhere")}};
  const auto projected = fit_with_options(*find_axis_method("arc:svd+projected:lm"), choice);
  ASSERT_TRUE(projected.error);
  EXPECT_EQ(projected.error->kind, NamedOptionsError::Kind::unknown_choice);
}

FitStatus status_of(const AxisMethod& m, const AxisInput& input) {
  return m.fit(input).summary.status;
}

TEST(AxisBadInput, EveryMethodGivesAStatus) {
  const gen::HingeScene scene = gen::ankle_scene();
  const auto angles = gen::arc_angles(0.0, 40 * kRadiansPerDegree, 20);
  const MarkerTrajectories good = gen::distal_trajectories(scene, angles);
  const MarkerTrajectories proximal = gen::proximal_trajectories(scene, 20);
  const MarkerTrajectories two = select_markers(good, std::vector<std::string>{"D0", "D1"});
  MarkerTrajectories collinear = good;  // D2 on the line D0–D1 in every frame
  for (int f = 0; f < 20; ++f) {
    collinear.positions.col(f * 4 + 2) = 0.5 * (good.at(f, 0) + good.at(f, 1));
    collinear.positions.col(f * 4 + 3) = 0.25 * good.at(f, 0) + 0.75 * good.at(f, 1);
  }
  MarkerTrajectories still = good;
  for (int f = 0; f < 20; ++f) still.positions.middleCols(f * 4, 4) = good.frame(0);
  MarkerTrajectories nan = good;
  nan.positions(1, 17) = kNaN;
  MarkerTrajectories inf = good;
  inf.positions(2, 5) = std::numeric_limits<double>::infinity();
  const MarkerTrajectories short_proximal = gen::proximal_trajectories(scene, 19);
  MarkerTrajectories line_proximal = proximal;
  for (int f = 0; f < 20; ++f) {
    line_proximal.positions.col(f * 4 + 2) = 0.5 * (proximal.at(f, 0) + proximal.at(f, 1));
    line_proximal.positions.col(f * 4 + 3) = 0.3 * proximal.at(f, 0) + 0.7 * proximal.at(f, 1);
  }
  MarkerTrajectories empty;
  for (const AxisMethod& m : axis_methods()) {
    SCOPED_TRACE(m.name);
    EXPECT_EQ(status_of(m, {.distal = &empty}), FitStatus::too_few_points);
    EXPECT_EQ(status_of(m, {.distal = nullptr}), FitStatus::too_few_points);
    if (m.pose_based) {
      EXPECT_EQ(status_of(m, {.distal = &two}), FitStatus::too_few_points);
      EXPECT_EQ(status_of(m, {.distal = &collinear}), FitStatus::degenerate_input);
    }
    EXPECT_EQ(status_of(m, {.distal = &still}), FitStatus::degenerate_input);
    EXPECT_EQ(status_of(m, {.distal = &nan}), FitStatus::non_finite_input);
    EXPECT_EQ(status_of(m, {.distal = &inf}), FitStatus::non_finite_input);
    EXPECT_EQ(status_of(m, {.distal = &good, .reference = Eigen::Vector3d(kNaN, 0, 0)}),
              FitStatus::non_finite_input);
    EXPECT_EQ(status_of(m, {.distal = &good, .proximal = &short_proximal}),
              FitStatus::degenerate_input);
    EXPECT_EQ(status_of(m, {.distal = &good, .proximal = &line_proximal}),
              FitStatus::degenerate_input);
    if (is_arc(m)) {
      EXPECT_EQ(status_of(m, {.distal = &good, .marker = 4}), FitStatus::too_few_points);
    }
    const AxisFit f = m.fit({.distal = &still});
    EXPECT_FALSE(f.summary.output_written);
    EXPECT_FALSE(f.axis.point.allFinite());
  }
}

TEST(AxisBadInput, MissingMarkersDropFramesForPoseMethodsOnly) {
  auto [scene, distal, proximal] = moving_arc(-10, 50, 24);
  const double size = spread(distal);  // before any marker goes missing
  // D1 unseen in frames 3 and 7, P2 unseen in frame 10 (three NaNs = missing, not invalid).
  for (const int f : {3, 7}) distal.positions.col(f * 4 + 1).setConstant(kNaN);
  proximal.positions.col(10 * 4 + 2).setConstant(kNaN);
  const Axis3 truth = gen::lab_axis(scene, scene.axis);
  const Eigen::Vector3d reference(150.0, -40.0, 260.0);
  for (const AxisMethod& m : axis_methods()) {
    if (m.axes != 1) continue;
    SCOPED_TRACE(m.name);
    const AxisFit fit = m.fit({.distal = &distal, .proximal = &proximal, .reference = reference});
    ASSERT_TRUE(fit.summary.ok()) << fit.summary.message;
    EXPECT_LE(angle_between_lines(fit.axis.direction, truth.direction), kExact);
    EXPECT_LE(point_error(fit.axis, truth, reference), kExact * size);
  }
}

TEST(AxisRegistry, NamesAreUniqueAndFindable) {
  std::set<std::string> names;
  for (const AxisMethod& m : axis_methods()) {
    EXPECT_TRUE(names.insert(m.name).second) << m.name;
    EXPECT_EQ(find_axis_method(m.name), &m);
    EXPECT_FALSE(m.reference.empty());
  }
  for (const char* n : {"gl", "bcls", "geometric-axis", "sara", "att", "mfha", "two-axis",
                        "arc:svd+geometric3d", "arc:svd+projected:riemann"}) {
    EXPECT_NE(find_axis_method(n), nullptr) << n;
  }
  EXPECT_EQ(find_axis_method("nope"), nullptr);
}

}  // namespace
}  // namespace arcid
