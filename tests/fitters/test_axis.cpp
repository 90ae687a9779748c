// Axis identification: the sign rule, a 2R chain with known D-H parameters recovered from its two
// noiseless arcs (generated with kinematics' D-H transforms), the special cases of parallel and
// intersecting axes, and the uncertainty estimate against a seeded Monte Carlo.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <boost/random/mersenne_twister.hpp>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "arcid/core/units.hpp"
#include "arcid/fitters/two_axis_identification.hpp"
#include "arcid/kinematics/transform.hpp"
#include "arcs.hpp"
#include "arcs3.hpp"
#include "eigen_assert.hpp"

namespace arcid {
namespace {

using std::numbers::pi;

// Noiseless arcs of ~100 mm about axes ~200 mm from the origin: rounding ~1e-13 mm, amplified by
// the 40° arc's conditioning (~(2/α)² ≈ 10) and by the D-H construction (feet of common normals:
// 1/sin α ≈ 1.2), so 1e-8 mm and 1e-10 rad leave a margin of ~1000.
constexpr double kLength = 1e-8;
constexpr double kAngle = 1e-10;

struct Chain2R {
  Transform3 world_T_base;
  DhParameters row0;  // UAJ → STJ
  DhParameters row1;  // STJ → marker (α = 0)

  Eigen::Vector3d marker(double q_dp, double q_ie) const {
    DhParameters r0 = row0, r1 = row1;
    r0.theta += q_dp;
    r1.theta += q_ie;
    return world_T_base * dh_standard(r0) * dh_standard(r1) * Eigen::Vector3d::Zero();
  }
  Eigen::Matrix3Xd arc(bool dp, double from, double to, int n) const {
    Eigen::Matrix3Xd p(3, n);
    for (int i = 0; i < n; ++i) {
      const double q = from + (to - from) * i / (n - 1);
      p.col(i) = dp ? marker(q, 0.0) : marker(0.0, q);
    }
    return p;
  }
};

// A chain whose base frame is already the canonical one of identify_two_axes (origin at the
// marker's foot on the UAJ, x₀ towards the marker at neutral): shift the base along and about
// z₀, which changes θ₀ and d₀ only.
Chain2R canonical(Chain2R c) {
  const Eigen::Vector3d m = dh_standard(c.row0) * dh_standard(c.row1) * Eigen::Vector3d::Zero();
  const double phi = std::atan2(m.y(), m.x());
  c.world_T_base = c.world_T_base * Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()) *
                   Eigen::Translation3d(0, 0, m.z());
  c.row0.theta -= phi;
  c.row0.d -= m.z();
  return c;
}

Chain2R ankle_like_chain() {
  Chain2R c;
  c.world_T_base = Eigen::Translation3d(120.0, -80.0, 200.0) *
                   Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -1).normalized());
  c.row0 = {10.4 * kRadiansPerDegree, 152.0, 56.24, 60.22 * kRadiansPerDegree};
  c.row1 = {-77.3 * kRadiansPerDegree, 8.44, 68.0, 0.0};
  return canonical(c);
}

void expect_dh(const DhParameters& actual, const DhParameters& expected, double length,
               double angle) {
  EXPECT_NEAR(std::remainder(actual.theta - expected.theta, 2 * pi), 0.0, angle);
  EXPECT_NEAR(actual.d, expected.d, length);
  EXPECT_NEAR(actual.a, expected.a, length);
  EXPECT_NEAR(std::remainder(actual.alpha - expected.alpha, 2 * pi), 0.0, angle);
}

TEST(AxisFromCircle, DirectionFollowsTheMotionByTheRightHandRule) {
  const Circle3 c{{1, 2, 3}, Eigen::Vector3d(0, 0, 1), 2.0};
  const Eigen::Matrix3Xd forward = test::arc3_points(c, 0.0, 1.0, 10);  // CCW about +z
  const Eigen::Matrix3Xd backward = forward.rowwise().reverse();
  ARCID_EXPECT_NEAR(axis_from_circle(c, forward).direction, Eigen::Vector3d(0, 0, 1), 0.0);
  ARCID_EXPECT_NEAR(axis_from_circle(c, backward).direction, Eigen::Vector3d(0, 0, -1), 0.0);
  Circle3 flipped = c;
  flipped.normal = -c.normal;
  ARCID_EXPECT_NEAR(axis_from_circle(flipped, forward).direction, Eigen::Vector3d(0, 0, 1), 0.0);
  ARCID_EXPECT_NEAR(axis_from_circle(c, forward).point, c.center, 0.0);
  // A positive rotation about the axis carries each point to the next.
  const Axis3 axis = axis_from_circle(c, forward);
  const Eigen::Vector3d moved = rotation_about_line(axis, 1.0 / 9.0) * forward.col(0);
  ARCID_EXPECT_NEAR(moved, forward.col(1), 1e-14);
}

TEST(IdentifyTwoAxes, RecoversTheDhParametersOfA2RChain) {
  const Chain2R truth = ankle_like_chain();
  const Eigen::Matrix3Xd dp = truth.arc(true, -40 * kRadiansPerDegree, 30 * kRadiansPerDegree, 66);
  const Eigen::Matrix3Xd ie = truth.arc(false, -20 * kRadiansPerDegree, 20 * kRadiansPerDegree, 41);
  for (const char* circle : {"geometric3d", "constrained", "projected:hyper"}) {
    SCOPED_TRACE(circle);
    const TwoAxisIdentification id =
        identify_two_axes(dp, ie, {.circle = find_circle3_method(circle)});
    ASSERT_EQ(id.summary.status, FitStatus::ok) << id.summary.message;
    // Axes: the base frame's z and origin, and frame 1's z (q increases ⇒ +z by the sign rule).
    const Eigen::Vector3d z0 = truth.world_T_base.linear().col(2);
    const Transform3 world_T_1 = truth.world_T_base * dh_standard(truth.row0);
    ARCID_EXPECT_NEAR(id.uaj.axis.direction, z0, kAngle);
    ARCID_EXPECT_NEAR(id.stj.axis.direction, Eigen::Vector3d(world_T_1.linear().col(2)), kAngle);
    ARCID_EXPECT_NEAR(id.base.origin, truth.world_T_base.translation(), kLength);
    ARCID_EXPECT_NEAR(id.neutral_marker, truth.marker(0, 0), 0.0);
    expect_dh(id.dh[0], truth.row0, kLength, kAngle);
    expect_dh(id.dh[1], truth.row1, kLength, kAngle);
    EXPECT_NEAR(id.angle, truth.row0.alpha, kAngle);
    EXPECT_NEAR(id.distance, truth.row0.a, kLength);
    EXPECT_EQ(id.common_normal.kind, LinePairKind::skew);
    // Noiseless arcs: σ̂ and every standard deviation vanish (to rounding).
    EXPECT_LT(id.uaj.noise_sigma, 1e-10);
    EXPECT_LT(id.distance_sd, 1e-9);
    // The identified chain reproduces both arcs.
    for (const double q : {-30 * kRadiansPerDegree, 0.0, 25 * kRadiansPerDegree}) {
      DhParameters r0 = id.dh[0], r1 = id.dh[1];
      r0.theta += q;
      r1.theta += q / 2;
      const Eigen::Vector3d p =
          to_transform(id.base) * dh_standard(r0) * dh_standard(r1) * Eigen::Vector3d::Zero();
      ARCID_EXPECT_NEAR(p, truth.marker(q, q / 2), 10 * kLength);
    }
  }
}

TEST(IdentifyTwoAxes, IntersectingAxes) {
  Chain2R c = ankle_like_chain();
  c.row0.a = 0.0;
  c = canonical(c);
  const TwoAxisIdentification id =
      identify_two_axes(c.arc(true, -40 * kRadiansPerDegree, 30 * kRadiansPerDegree, 66),
                        c.arc(false, -0.4, 0.4, 41));
  ASSERT_EQ(id.summary.status, FitStatus::ok);
  EXPECT_EQ(id.common_normal.kind, LinePairKind::intersecting);
  EXPECT_NEAR(id.distance, 0.0, kLength);
  expect_dh(id.dh[0], c.row0, kLength, kAngle);
  expect_dh(id.dh[1], c.row1, kLength, kAngle);
}

TEST(IdentifyTwoAxes, ParallelAxes) {
  Chain2R c = ankle_like_chain();
  c.row0.alpha = 0.0;
  c = canonical(c);
  const TwoAxisIdentification id =
      identify_two_axes(c.arc(true, -40 * kRadiansPerDegree, 30 * kRadiansPerDegree, 66),
                        c.arc(false, -0.4, 0.4, 41));
  ASSERT_EQ(id.summary.status, FitStatus::ok);
  EXPECT_EQ(id.common_normal.kind, LinePairKind::parallel);
  EXPECT_NEAR(id.angle, 0.0, kAngle);
  EXPECT_NEAR(id.distance, c.row0.a, kLength);
  // Parallel: the common normal is taken through the base origin, so d₀ = 0 (lines.hpp).
  EXPECT_NEAR(id.dh[0].d, 0.0, kLength);
  EXPECT_NEAR(id.dh[0].a, c.row0.a, kLength);
}

TEST(IdentifyTwoAxes, FailedArcIsReported) {
  const Chain2R c = ankle_like_chain();
  Eigen::Matrix3Xd ie = c.arc(false, -0.3, 0.3, 10);
  ie(0, 3) = std::numeric_limits<double>::quiet_NaN();
  const TwoAxisIdentification id = identify_two_axes(c.arc(true, -0.5, 0.5, 20), ie);
  EXPECT_EQ(id.summary.status, FitStatus::non_finite_input);
  EXPECT_FALSE(id.summary.output_written);
  Eigen::Matrix3Xd line(3, 5);
  for (int i = 0; i < 5; ++i) line.col(i) = Eigen::Vector3d(1, 2, 3) * i;
  EXPECT_EQ(identify_two_axes(line, ie).summary.status, FitStatus::degenerate_input);
}

TEST(IdentifyTwoAxes, TheSameArcTwiceIsDegenerate) {
  const Chain2R c = ankle_like_chain();
  const Eigen::Matrix3Xd dp = c.arc(true, -40 * kRadiansPerDegree, 30 * kRadiansPerDegree, 30);
  const TwoAxisIdentification id = identify_two_axes(dp, dp);
  EXPECT_EQ(id.summary.status, FitStatus::degenerate_input);
  EXPECT_NE(std::string(id.summary.message).find("same axis"), std::string::npos);
  EXPECT_EQ(id.common_normal.kind, LinePairKind::coincident);
  for (const DhParameters& row : id.dh) EXPECT_TRUE(std::isnan(row.theta) && std::isnan(row.a));
  EXPECT_TRUE(std::isnan(id.angle_sd));
}

TEST(IdentifyTwoAxes, ParallelAxesSayTheirFirstRowIsAConvention) {
  Chain2R c = ankle_like_chain();
  c.row0.alpha = 0.0;
  c = canonical(c);
  const TwoAxisIdentification id =
      identify_two_axes(c.arc(true, -40 * kRadiansPerDegree, 30 * kRadiansPerDegree, 66), c.arc(false, -0.4, 0.4, 41));
  EXPECT_NE(std::string(id.summary.message).find("parallel"), std::string::npos);
  EXPECT_TRUE(std::isnan(id.dh_sd[0].theta));
  EXPECT_TRUE(std::isnan(id.dh_sd[0].d));
}

TEST(IdentifyTwoAxes, ThreePointArcsSayThereIsNoUncertainty) {
  const Chain2R c = ankle_like_chain();
  const TwoAxisIdentification id =
      identify_two_axes(c.arc(true, -0.5, 0.5, 3), c.arc(false, -0.4, 0.4, 20));
  EXPECT_EQ(id.summary.status, FitStatus::ok);
  EXPECT_NE(std::string(id.summary.message).find("3 points"), std::string::npos);
  EXPECT_TRUE(std::isnan(id.angle_sd));
  EXPECT_TRUE(std::isfinite(id.angle));
}

TEST(IdentifyTwoAxes, AFailedFitLeavesTheDhRowsNaNAndABadNeutralIndexFails) {
  const Chain2R c = ankle_like_chain();
  Eigen::Matrix3Xd line(3, 5);
  for (int i = 0; i < 5; ++i) line.col(i) = Eigen::Vector3d(1, 2, 3) * i;
  const TwoAxisIdentification failed = identify_two_axes(line, c.arc(false, -0.3, 0.3, 10));
  for (const DhParameters& row : failed.dh) {
    EXPECT_TRUE(std::isnan(row.theta) && std::isnan(row.d) && std::isnan(row.a) &&
                std::isnan(row.alpha));
  }
  const TwoAxisIdentification bad_index = identify_two_axes(
      c.arc(true, -0.5, 0.5, 20), c.arc(false, -0.3, 0.3, 10), {.neutral_index = -5});
  EXPECT_EQ(bad_index.summary.status, FitStatus::invalid_options);
  EXPECT_FALSE(bad_index.summary.output_written);
  const TwoAxisIdentification past_end = identify_two_axes(
      c.arc(true, -0.5, 0.5, 20), c.arc(false, -0.3, 0.3, 10), {.neutral_index = 10});
  EXPECT_EQ(past_end.summary.status, FitStatus::invalid_options);
  EXPECT_FALSE(past_end.summary.output_written);
}

// Every reported standard deviation (each axis's direction and point, the angle and distance
// between the axes, every D-H entry) matches the spread over seeded noisy repetitions of the same
// protocol. An SD estimated from N trials has relative standard error 1/√(2(N−1)) (3.5 % at
// N = 400; the rms over two tilt components is tighter); the linearisation is accurate to
// O(σ/R) ≈ 1e-3 here. ±20 % is then a >5σ band that still catches a wrong covariance entry
// (centre variance read for a tilt: mm² for rad²), a wrong factor (√2), or σ² for σ.
TEST(IdentifyTwoAxes, EveryUncertaintyMatchesMonteCarlo) {
  const Chain2R c = ankle_like_chain();
  const Eigen::Matrix3Xd dp = c.arc(true, -40 * kRadiansPerDegree, 30 * kRadiansPerDegree, 66);
  const Eigen::Matrix3Xd ie = c.arc(false, -20 * kRadiansPerDegree, 20 * kRadiansPerDegree, 41);
  const double sigma = 0.4;  // mm (docs/kinematics.md §4.2, the digitizer reading)
  const std::uint64_t seed = test::seed_for("UncertaintyMatchesMonteCarlo");
  constexpr int kTrials = 400;
  const double band = 5.0 / std::sqrt(2.0 * (kTrials - 1)) + 0.02;  // 5σ + linearisation
  // Per reported quantity: the trials' values (vectors for directions and points) and the mean
  // of the predicted SD.
  std::vector<std::string> names{"uaj direction", "uaj point", "stj direction", "stj point",
                                 "angle",         "distance",  "theta0",        "d0",
                                 "a0",            "alpha0",    "theta1",        "d1",
                                 "a1"};
  std::vector<std::vector<Eigen::Vector3d>> values(names.size());
  std::vector<double> predicted(names.size(), 0.0);
  for (int t = 0; t < kTrials; ++t) {
    // Keep the neutral point fixed (index 20) so the Monte Carlo matches the stated linearisation.
    const TwoAxisIdentification id =
        identify_two_axes(test::add_noise(dp, sigma, seed + 2 * t),
                          test::add_noise(ie, sigma, seed + 2 * t + 1), {.neutral_index = 20});
    ASSERT_EQ(id.summary.status, FitStatus::ok) << "seed " << seed << " trial " << t;
    const auto scalar = [](double v) { return Eigen::Vector3d(v, 0, 0); };
    const std::vector<std::pair<Eigen::Vector3d, double>> row{
        {id.uaj.axis.direction, id.uaj.direction_sd},
        {id.uaj.axis.point, id.uaj.point_sd},
        {id.stj.axis.direction, id.stj.direction_sd},
        {id.stj.axis.point, id.stj.point_sd},
        {scalar(id.angle), id.angle_sd},
        {scalar(id.distance), id.distance_sd},
        {scalar(id.dh[0].theta), id.dh_sd[0].theta},
        {scalar(id.dh[0].d), id.dh_sd[0].d},
        {scalar(id.dh[0].a), id.dh_sd[0].a},
        {scalar(id.dh[0].alpha), id.dh_sd[0].alpha},
        {scalar(id.dh[1].theta), id.dh_sd[1].theta},
        {scalar(id.dh[1].d), id.dh_sd[1].d},
        {scalar(id.dh[1].a), id.dh_sd[1].a}};
    for (std::size_t k = 0; k < row.size(); ++k) {
      values[k].push_back(row[k].first);
      predicted[k] += row[k].second / kTrials;
    }
  }
  // √(Σ‖v − v̄‖²/(N − 1)): for a unit direction the rms tilt (radians, small angles), for a
  // point √trace of its covariance, for a scalar its SD.
  const auto spread = [](const std::vector<Eigen::Vector3d>& v) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& x : v) mean += x / static_cast<double>(v.size());
    double sq = 0;
    for (const auto& x : v) sq += (x - mean).squaredNorm();
    return std::sqrt(sq / static_cast<double>(v.size() - 1));
  };
  SCOPED_TRACE("seed " + std::to_string(seed));
  for (std::size_t k = 0; k < names.size(); ++k) {
    EXPECT_GT(predicted[k], 0.0) << names[k];
    EXPECT_NEAR(predicted[k] / spread(values[k]), 1.0, band) << names[k];
  }
}

// estimate_axis's covariance fields: the SDs are the stated functions of the covariance, σ̂
// estimates the noise (2n − 6 residual degrees of freedom: relative SE 1/√(2(2n − 6)) = 2.5 % at
// n = 400, so ±10 % is 4 SE), and the covariance is symmetric positive definite.
TEST(EstimateAxis, CovarianceFieldsAreConsistent) {
  const Chain2R c = ankle_like_chain();
  const double sigma = 0.4;
  const AxisEstimate e = estimate_axis(
      test::add_noise(c.arc(true, -40 * kRadiansPerDegree, 30 * kRadiansPerDegree, 400), sigma, test::seed_for("Cov")));
  ASSERT_TRUE(e.fit.summary.ok());
  const Eigen::Matrix<double, 6, 6>& cov = e.covariance;
  ASSERT_TRUE(cov.allFinite());
  EXPECT_LT((cov - cov.transpose()).cwiseAbs().maxCoeff(), 1e-12 * cov.cwiseAbs().maxCoeff());
  EXPECT_GT(cov.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff(), 0.0);
  EXPECT_DOUBLE_EQ(e.point_sd, std::sqrt(cov(0, 0) + cov(1, 1) + cov(2, 2)));
  EXPECT_DOUBLE_EQ(e.direction_sd, std::sqrt(cov(3, 3) + cov(4, 4)));
  EXPECT_NEAR(e.noise_sigma / sigma, 1.0, 0.1);
  // Too few points for residual degrees of freedom: NaN, not a number made up.
  const AxisEstimate three = estimate_axis(c.arc(true, -40 * kRadiansPerDegree, 30 * kRadiansPerDegree, 3));
  EXPECT_TRUE(std::isnan(three.direction_sd));
  EXPECT_TRUE(std::isnan(three.point_sd));
}

}  // namespace
}  // namespace arcid
