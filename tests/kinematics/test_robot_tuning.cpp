// Patient tuning: recovers the settings of a synthetic patient built from the robot's own axes,
// reports misalignment equal to the perturbation applied, and flags bad input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <boost/random/mersenne_twister.hpp>
#include <boost/random/uniform_real_distribution.hpp>
#include <cmath>
#include <numbers>

#include "arcid/core/units.hpp"
#include "arcid/kinematics/robot/trajectory.hpp"
#include "arcid/kinematics/robot/tuning.hpp"

namespace arcid {
namespace {

// Closed-form line crossings of O(0.1 m) coordinates: a few ulp.
constexpr double kSettingTolerance = 1e-15;

Axis3 moved(const Transform3& T, const Axis3& a) {
  return Axis3{T * a.point, T.linear() * a.direction};
}

TEST(RobotTuning, RecoversTheSettingsOfASyntheticPatient) {
  boost::random::mt19937_64 engine(5);
  boost::random::uniform_real_distribution<double> d1(0.035, 0.056), d2(0.054, 0.093);
  boost::random::uniform_real_distribution<double> slide(-0.05, 0.05), turn(-0.5, 0.5);
  for (StjReading r : {StjReading::literal, StjReading::elevation, StjReading::projections}) {
    for (int trial = 0; trial < 20; ++trial) {
      RobotGeometry g = seed_robot_geometry();
      g.stj_reading = r;
      const double true_d1 = d1(engine), true_d2 = d2(engine);
      // The patient's sole frame differs from the platform frame by a slide in the sole plane
      // along x and a turn about the vertical: neither changes the settings.
      const PatientAxes own = robot_axes_in_platform(with_settings(g, true_d1, true_d2));
      Transform3 sole_T_platform = Transform3::Identity();
      sole_T_platform.rotate(Eigen::AngleAxisd(turn(engine), Eigen::Vector3d::UnitZ()));
      sole_T_platform.pretranslate(Eigen::Vector3d(slide(engine), 0, 0));
      // Axis directions are sign-free: flip the STJ's.
      Axis3 stj = moved(sole_T_platform, own.stj);
      stj.direction = -stj.direction;
      const PatientAxes patient{moved(sole_T_platform, own.uaj), stj};
      const RobotTuning t = tune_robot(g, patient);
      ASSERT_EQ(t.status, TuningStatus::ok) << t.message;
      EXPECT_NEAR(t.d1, true_d1, kSettingTolerance);
      EXPECT_NEAR(t.d2, true_d2, kSettingTolerance);
      EXPECT_LT(t.uaj.angle, 1e-7);  // acos near 1 loses half the digits: √ε ≈ 1.5e-8
      EXPECT_LT(t.stj.angle, 1e-7);
      EXPECT_LT(t.uaj.max_distance, 1e-14);
      EXPECT_LT(t.stj.max_distance, 1e-14);
      // The re-run design check uses exactly the tuned setting.
      ASSERT_EQ(t.design.settings.size(), 1u);
      EXPECT_EQ(t.design.settings[0].d1, t.d1);
      EXPECT_EQ(t.design.settings[0].d2, t.d2);
    }
  }
}

TEST(RobotTuning, MisalignmentEqualsThePerturbation) {
  const RobotGeometry g = seed_robot_geometry();
  const PatientAxes own = robot_axes_in_platform(with_settings(g, 0.045, 0.080));
  // Tilt the UAJ by 6° about x (through its midline point) and turn the STJ by 5° about a
  // horizontal axis through its heel point: the crossings, hence the settings, stay.
  const Transform3 tilt =
      rotation_about_line(Axis3{own.uaj.point, Eigen::Vector3d::UnitX()}, 6 * kRadiansPerDegree);
  const Eigen::Vector3d normal = own.stj.direction.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Transform3 turn = rotation_about_line(Axis3{own.stj.point, normal}, 5 * kRadiansPerDegree);
  const RobotTuning t = tune_robot(g, PatientAxes{moved(tilt, own.uaj), moved(turn, own.stj)});
  ASSERT_EQ(t.status, TuningStatus::ok);
  EXPECT_NEAR(t.d1, 0.045, 1e-12);
  EXPECT_NEAR(t.d2, 0.080, 1e-12);
  EXPECT_NEAR(t.uaj.angle, 6 * kRadiansPerDegree, 1e-12);
  EXPECT_NEAR(t.stj.angle, 5 * kRadiansPerDegree, 1e-12);
  // Both pairs intersect at the landmark; over ±4 cm the patient's axis strays by 4 cm·sin θ.
  EXPECT_LT(t.uaj.distance, 1e-12);
  EXPECT_LT(t.stj.distance, 1e-12);
  EXPECT_NEAR(t.uaj.max_distance, 0.04 * std::sin(6 * kRadiansPerDegree), 1e-12);
  EXPECT_NEAR(t.stj.max_distance, 0.04 * std::sin(5 * kRadiansPerDegree), 1e-12);
}

TEST(RobotTuning, ClampsOutOfRangeSettingsAndFlagsBadAxes) {
  const RobotGeometry g = seed_robot_geometry();
  const PatientAxes tall = robot_axes_in_platform(with_settings(g, 0.045, 0.120));
  RobotTuning t = tune_robot(g, tall);
  EXPECT_EQ(t.status, TuningStatus::clamped);
  EXPECT_NEAR(t.d2_exact, 0.120, 1e-15);
  EXPECT_EQ(t.d2, g.d2_range.hi);
  // The platform is 27 mm too low: the UAJs are parallel 27 mm apart.
  EXPECT_NEAR(t.uaj.distance, 0.027, 1e-12);
  TuningOptions keep;
  keep.clamp_to_ranges = false;
  const RobotTuning kept = tune_robot(g, tall, keep);
  EXPECT_EQ(kept.status, TuningStatus::out_of_range);
  EXPECT_EQ(kept.d2, kept.d2_exact);
  EXPECT_TRUE(kept.output_written);

  PatientAxes sagittal = tall;
  sagittal.uaj.direction = Eigen::Vector3d(1, 0, 0.1);
  EXPECT_EQ(tune_robot(g, sagittal).status, TuningStatus::degenerate_axes);
  PatientAxes flat = tall;
  flat.stj.direction = Eigen::Vector3d(1, 0.3, 0);
  EXPECT_EQ(tune_robot(g, flat).status, TuningStatus::degenerate_axes);
  PatientAxes nan = tall;
  nan.stj.point.x() = kNaN;
  t = tune_robot(g, nan);
  EXPECT_EQ(t.status, TuningStatus::non_finite_input);
  EXPECT_FALSE(t.output_written);
  EXPECT_TRUE(std::isnan(t.d1));
}

TEST(RobotTuning, SoleFrameFromLandmarks) {
  // A known sole frame: turned 30° about z and shifted; landmarks placed in it and mapped out.
  Transform3 input_T_sole = Transform3::Identity();
  input_T_sole.rotate(Eigen::AngleAxisd(0.5, Eigen::Vector3d(0.1, -0.2, 1).normalized()));
  input_T_sole.pretranslate(Eigen::Vector3d(120, -40, 15));
  const Eigen::Vector3d heel(-60, 0, 0), toe(150, 0, 0), medial(20, 45, 0);
  const auto sole_T_input =
      sole_frame_from_landmarks(input_T_sole * heel, input_T_sole * toe, input_T_sole * medial);
  ASSERT_TRUE(sole_T_input.has_value());
  // The recovered frame is the known one with its origin moved to the heel.
  const Transform3 expected = Eigen::Translation3d(-heel) * input_T_sole.inverse();
  // Coordinates of O(200) composed twice: a few ulp of 200.
  EXPECT_LT((sole_T_input->matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_FALSE(sole_frame_from_landmarks(heel, toe, Eigen::Vector3d(40, 0, 0)).has_value());
  EXPECT_FALSE(sole_frame_from_landmarks(heel, heel, medial).has_value());
  EXPECT_FALSE(sole_frame_from_landmarks(heel, toe, Eigen::Vector3d(kNaN, 0, 0)).has_value());
}

TEST(RobotTuning, AnkleModelInputGivesItsUajHeightAndTilt) {
  // docs/kinematics.md §1.2-1.3: the Dul & Johnson UAJ is 57.6 mm above P_f, tilted 7.3° from the
  // horizontal and turned 37.6° from the knee axis (printed to 0.1 mm / 0.1°).
  const PatientAxes p = patient_axes_from_ankle_model(AnkleModel{});
  const RobotTuning t = tune_robot(seed_robot_geometry(), p);
  EXPECT_NEAR(t.d2_exact, 0.0576, 5e-5);
  EXPECT_NEAR(t.uaj.angle / kRadiansPerDegree, 7.3, 0.05);
  EXPECT_NEAR(std::abs(t.foot_rotation) / kRadiansPerDegree, 37.6, 0.05);
  // Its STJ meets the sole in front of the malleolar line: D1 < 0, far outside [3.5, 5.6] cm.
  EXPECT_EQ(t.status, TuningStatus::clamped);
  EXPECT_LT(t.d1_exact, 0.0);
  // The left foot is the mirror image and tunes to the same settings.
  AnkleParameters left = AnkleParameters::dul_johnson();
  left.side = FootSide::left;
  const RobotTuning tl =
      tune_robot(seed_robot_geometry(), patient_axes_from_ankle_model(AnkleModel{left}));
  EXPECT_NEAR(tl.d1_exact, t.d1_exact, 1e-12);
  EXPECT_NEAR(tl.d2_exact, t.d2_exact, 1e-12);
}

// The robot's results have the shape of FitSummary: not_run and nothing written until computed,
// output_written exactly when the status promises an output.
TEST(RobotResults, FailClosedUntilComputed) {
  const RobotTuning tuning;
  EXPECT_EQ(tuning.status, TuningStatus::not_run);
  EXPECT_FALSE(tuning.output_written);
  EXPECT_EQ(to_string(tuning.status), "not_run");
  const RobotTrajectory trajectory;
  EXPECT_EQ(trajectory.status, TrajectoryStatus::not_run);
  EXPECT_FALSE(trajectory.output_written);
  EXPECT_EQ(to_string(trajectory.status), "not_run");
  const ForwardSolution forward;
  EXPECT_EQ(forward.status, RobotStatus::not_run);
  EXPECT_FALSE(forward.output_written);

  const RobotGeometry g = seed_robot_geometry();
  const RobotTuning tuned = tune_robot(g, robot_axes_in_platform(g));
  EXPECT_TRUE(tuned.output_written) << tuned.message;
  EXPECT_TRUE(robot_trajectory(g, Exercise{}).output_written);
  const ForwardSolution solved = solve_forward(g, leg_lengths(g, Eigen::Vector2d(0.1, 0.05)));
  EXPECT_EQ(solved.output_written, std::isfinite(solved.q(0))) << solved.message;
  EXPECT_TRUE(solved.output_written) << solved.message;
}

}  // namespace
}  // namespace arcid
