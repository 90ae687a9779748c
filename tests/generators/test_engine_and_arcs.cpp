#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <thread>
#include <vector>

#include "arcid/generators/generators.hpp"
#include "eigen_assert.hpp"

namespace arcid::gen {
namespace {

using std::numbers::pi;

// Exact points are evaluated with a few trigonometric calls: ulp-level at unit scale.
constexpr double kExact = 1e-12;

Arc2Spec noisy_spec() {
  Arc2Spec spec;
  spec.circle = Circle2{{3.0, -2.0}, 5.0};
  spec.span = 2.0;
  spec.n = 30;
  spec.spacing = Spacing::random;
  return spec;
}

TEST(TrialEngine, SameIndicesSameStreamDifferentIndicesDifferentStreams) {
  Engine a = trial_engine(7, 3, 11), b = trial_engine(7, 3, 11);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a(), b());
  // Changing any one index changes the stream.
  const std::uint64_t first = trial_engine(7, 3, 11)();
  EXPECT_NE(trial_engine(8, 3, 11)(), first);
  EXPECT_NE(trial_engine(7, 4, 11)(), first);
  EXPECT_NE(trial_engine(7, 3, 12)(), first);
  // Swapping indices does not alias streams.
  EXPECT_NE(trial_seed(1, 2, 3), trial_seed(1, 3, 2));
  EXPECT_NE(trial_seed(1, 2, 3), trial_seed(2, 1, 3));
}

Eigen::Matrix2Xd trial_points(std::uint64_t trial) {
  Engine engine = trial_engine(2026, 1, trial);
  return make_arc2_trial(noisy_spec(), NoiseModel::gaussian(0.06), engine).points;
}

TEST(TrialEngine, TrialsDoNotDependOnCallOrderOrThreadCount) {
  constexpr int kTrials = 32;
  std::vector<Eigen::Matrix2Xd> sequential;
  for (int t = 0; t < kTrials; ++t) sequential.push_back(trial_points(t));
  // Reverse order, one at a time: trial k alone equals trial k after the others.
  for (int t = kTrials - 1; t >= 0; --t)
    EXPECT_TRUE((trial_points(t).array() == sequential[t].array()).all());
  for (int threads : {2, 3, 4}) {
    std::vector<Eigen::Matrix2Xd> parallel(kTrials);
    std::vector<std::thread> pool;
    for (int w = 0; w < threads; ++w) {
      pool.emplace_back([&parallel, w, threads] {
        for (int t = w; t < kTrials; t += threads) parallel[t] = trial_points(t);
      });
    }
    for (std::thread& th : pool) th.join();
    for (int t = 0; t < kTrials; ++t) {
      EXPECT_TRUE((parallel[t].array() == sequential[t].array()).all()) << "trial " << t;
    }
  }
}

TEST(ArcAngles, Spacings) {
  Engine engine(1);
  const Eigen::VectorXd u = arc_angles(0.5, 2.0, 5, Spacing::uniform, engine);
  ARCID_EXPECT_NEAR(u, Eigen::VectorXd::LinSpaced(5, 0.5, 2.5), kExact);
  const Eigen::VectorXd c = arc_angles(0.0, 1.0, 11, Spacing::clustered_ends, engine);
  EXPECT_NEAR(c(0), 0.0, kExact);
  EXPECT_NEAR(c(10), 1.0, kExact);
  EXPECT_NEAR(c(5), 0.5, kExact);
  EXPECT_LT(c(1) - c(0), 0.5 * (c(6) - c(5)));  // gaps at the ends are much smaller
  EXPECT_LT(c(10) - c(9), 0.5 * (c(6) - c(5)));
  const Eigen::VectorXd r = arc_angles(-1.0, 2.0, 200, Spacing::random, engine);
  for (Eigen::Index k = 0; k < r.size(); ++k) {
    EXPECT_GE(r(k), -1.0);
    EXPECT_LT(r(k), 1.0);
    if (k > 0) {
      EXPECT_LE(r(k - 1), r(k));
    }
  }
  EXPECT_EQ(arc_angles(0.3, 1.0, 1, Spacing::uniform, engine).size(), 1);
  EXPECT_EQ(arc_angles(0.3, 1.0, 1, Spacing::uniform, engine)(0), 0.3);
}

TEST(Arc2Trial, ExactPointsLieOnTheCircle) {
  Arc2Spec spec = noisy_spec();
  spec.spacing = Spacing::uniform;
  Engine engine(5);
  const Arc2Trial trial = make_arc2_trial(spec, NoiseModel::none(), engine);
  ASSERT_EQ(trial.points.cols(), 30);
  EXPECT_TRUE((trial.points.array() == trial.true_points.array()).all());
  for (Eigen::Index k = 0; k < trial.points.cols(); ++k) {
    const Eigen::Vector2d d = trial.true_points.col(k) - spec.circle.center;
    EXPECT_NEAR(d.norm(), spec.circle.radius, kExact);
    EXPECT_NEAR(std::atan2(d.y(), d.x()), trial.true_angles(k), kExact);
  }
  EXPECT_NEAR(trial.true_angles(29) - trial.true_angles(0), spec.span, kExact);
}

TEST(Arc3Trial, PointRotatedAboutAnAxis) {
  Arc3Spec spec;
  spec.axis = Axis3{{1, 2, 3}, Eigen::Vector3d(1, -1, 2)};  // not unit: the generator normalises
  spec.point = Eigen::Vector3d(4, 0, 1);
  spec.start_angle = -0.3;
  spec.span = 1.5;
  spec.n = 25;
  spec.spacing = Spacing::clustered_ends;
  Engine engine(9);
  const Arc3Trial trial = make_arc3_trial(spec, NoiseModel::none(), engine);
  const Eigen::Vector3d u = spec.axis.direction.normalized();
  ARCID_EXPECT_NEAR(trial.truth.normal, u, kExact);
  ARCID_EXPECT_NEAR(trial.true_axis.point, trial.truth.center, 0.0);
  for (Eigen::Index k = 0; k < trial.points.cols(); ++k) {
    const Eigen::Vector3d p = trial.true_points.col(k);
    EXPECT_NEAR((p - trial.truth.center).norm(), trial.truth.radius, kExact);
    EXPECT_NEAR(u.dot(p - trial.truth.center), 0.0, kExact);
    // The rotation taking spec.point to p about the axis has angle true_angles(k).
    const Eigen::Matrix3d R = Eigen::AngleAxisd(trial.true_angles(k), u).toRotationMatrix();
    ARCID_EXPECT_NEAR(
        p, Eigen::Vector3d(trial.truth.center + R * (spec.point - trial.truth.center)), kExact);
  }
  EXPECT_NEAR(trial.true_angles(0), -0.3, kExact);
}

TEST(ArcSpecs, InvalidSpecsGiveNaNPoints) {
  Engine engine(3);
  Arc2Spec bad2;
  bad2.circle.radius = 0.0;
  EXPECT_FALSE(validate(bad2).empty());
  EXPECT_TRUE(make_arc2_trial(bad2, NoiseModel::none(), engine).points.array().isNaN().all());
  Arc3Spec bad3;
  bad3.point = Eigen::Vector3d(0, 0, 5);  // on the axis
  EXPECT_FALSE(validate(bad3).empty());
  EXPECT_TRUE(make_arc3_trial(bad3, NoiseModel::none(), engine).points.array().isNaN().all());
  Arc2Spec none;
  none.n = 0;
  EXPECT_FALSE(validate(none).empty());
  EXPECT_EQ(make_arc2_trial(none, NoiseModel::none(), engine).points.cols(), 0);
  EXPECT_TRUE(validate(Arc2Spec{}).empty());
  EXPECT_TRUE(validate(Arc3Spec{}).empty());
}

}  // namespace
}  // namespace arcid::gen
