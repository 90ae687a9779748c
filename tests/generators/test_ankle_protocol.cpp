#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "arcid/core/units.hpp"
#include "arcid/generators/ankle_protocol.hpp"
#include "arcs.hpp"
#include "eigen_assert.hpp"

namespace arcid::gen {
namespace {

constexpr double kExact = 1e-9;  // mm: FK of points ≤ 600 mm from the origin

// Distance of each point from the circle (in-plane and out-of-plane parts combined).
double max_circle_distance(const Eigen::Matrix3Xd& points, const Circle3& c) {
  double worst = 0.0;
  for (Eigen::Index k = 0; k < points.cols(); ++k) {
    const Eigen::Vector3d w = points.col(k) - c.center;
    const double h = c.normal.dot(w);
    const double rho = (w - h * c.normal).norm();
    worst = std::max(worst, std::hypot(h, rho - c.radius));
  }
  return worst;
}

TEST(AnkleProtocol, SimulatedProtocolGroundTruth) {
  const AnkleModel model;
  Engine engine(1);
  const AnkleTrial trial =
      make_ankle_trial(model, AnkleProtocolSpec::simulated(), NoiseModel::none(), engine);
  ASSERT_EQ(trial.dp.points.cols(), 66);
  ASSERT_EQ(trial.ie.points.cols(), 41);
  // linspace(−40, 30, 66) and −20..20° in 1° steps.
  ARCID_EXPECT_NEAR(trial.dp.true_angles,
                    Eigen::VectorXd::LinSpaced(66, -40, 30) * kRadiansPerDegree, 1e-15);
  EXPECT_NEAR(trial.ie.true_angles(1) - trial.ie.true_angles(0), kRadiansPerDegree, 1e-15);
  // Each arc is a circle about its true axis.
  EXPECT_LE(max_circle_distance(trial.dp.points, trial.dp.truth), kExact);
  EXPECT_LE(max_circle_distance(trial.ie.points, trial.ie.truth), kExact);
  ARCID_EXPECT_NEAR(trial.dp.truth.normal, model.uaj().direction, kExact);
  ARCID_EXPECT_NEAR(trial.ie.truth.normal, model.stj(0).direction, kExact);
  ARCID_EXPECT_NEAR(trial.dp.points.col(0), model.marker({-40, 0}), kExact);
  ARCID_EXPECT_NEAR(trial.ie.points.col(40), model.marker({0, 20}), kExact);
  // Ground truth of the UAJ → STJ step and of the marker.
  EXPECT_NEAR(trial.true_uaj_to_stj.a, common_normal(trial.true_uaj, trial.true_stj).distance,
              kExact);
  EXPECT_NEAR(trial.true_uaj_stj_angle_deg, model.uaj_stj_angle_deg(), 1e-12);
  ARCID_EXPECT_NEAR(trial.true_marker_in_foot, Eigen::Vector3d(0, -140, 0), 0.0);
  // Radii: the distance of the standing marker from each axis line, computed directly.
  for (const auto& [arc, axis] :
       {std::pair{&trial.dp, trial.true_uaj}, std::pair{&trial.ie, trial.true_stj}}) {
    const Eigen::Vector3d w = model.marker({}) - axis.point;
    EXPECT_NEAR(arc->truth.radius, (w - axis.direction * axis.direction.dot(w)).norm(), kExact);
  }
}

TEST(AnkleProtocol, ExperimentalProtocolAndHeldAngles) {
  AnkleProtocolSpec spec = AnkleProtocolSpec::experimental();
  EXPECT_EQ(spec.dp_count, 13);
  EXPECT_EQ(spec.ie_count, 12);
  spec.ie_arc_dp_deg = 15.0;
  spec.dp_arc_ie_deg = -5.0;
  AnkleParameters p = AnkleParameters::dul_johnson();
  p.side = FootSide::left;
  const AnkleModel model(p);
  Engine engine(2);
  const AnkleTrial trial = make_ankle_trial(model, spec, NoiseModel::none(), engine);
  ASSERT_EQ(trial.dp.points.cols(), 13);
  ASSERT_EQ(trial.ie.points.cols(), 12);
  ARCID_EXPECT_NEAR(trial.ie.truth.normal, model.stj(15.0).direction, kExact);
  ARCID_EXPECT_NEAR(trial.ie.points.col(0), model.marker({15, -20}), kExact);
  ARCID_EXPECT_NEAR(trial.dp.points.col(12), model.marker({30, -5}), kExact);
  EXPECT_LE(max_circle_distance(trial.ie.points, trial.ie.truth), kExact);
  EXPECT_LE(max_circle_distance(trial.dp.points, trial.dp.truth), kExact);
}

TEST(AnkleProtocol, NoiseIsAddedWithTheModelsSigmaAndIsReproducible) {
  const AnkleModel model;
  const AnkleProtocolSpec spec = AnkleProtocolSpec::simulated();
  const NoiseModel noise = NoiseModel::gaussian(kAnkleSigmaDigitizer);
  Engine a = trial_engine(test::seed_for("AnkleProtocol.Noise"), 4, 0);
  Engine b = trial_engine(test::seed_for("AnkleProtocol.Noise"), 4, 0);
  const AnkleTrial ta = make_ankle_trial(model, spec, noise, a);
  const AnkleTrial tb = make_ankle_trial(model, spec, noise, b);
  EXPECT_TRUE((ta.dp.points.array() == tb.dp.points.array()).all());
  EXPECT_TRUE((ta.ie.points.array() == tb.ie.points.array()).all());
  // 3·107 coordinates: the sample variance of the noise is within 4 SE of σ².
  Eigen::ArrayXd e(3 * (66 + 41));
  e << (ta.dp.points - ta.dp.true_points).reshaped().array(),
      (ta.ie.points - ta.ie.true_points).reshaped().array();
  const double s2 = kAnkleSigmaDigitizer * kAnkleSigmaDigitizer;
  EXPECT_NEAR(e.square().mean(), s2, 4 * s2 * std::sqrt(2.0 / e.size()));
}

TEST(AnkleProtocol, InvalidSpecGivesNaN) {
  AnkleProtocolSpec spec;
  spec.ie_range.hi = kNaN;
  EXPECT_FALSE(validate(spec).empty());
  Engine engine(1);
  const AnkleTrial trial = make_ankle_trial(AnkleModel{}, spec, NoiseModel::none(), engine);
  EXPECT_TRUE(trial.ie.points.array().isNaN().all());
}

}  // namespace
}  // namespace arcid::gen
