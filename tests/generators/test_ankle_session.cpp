#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <thread>
#include <vector>

#include "arcid/core/units.hpp"
#include "arcid/generators/ankle_session.hpp"
#include "arcid/kinematics/ankle/workspace.hpp"

namespace arcid::gen {
namespace {

// The seed's simulated protocol (66 DP and 41 IE points over the full ranges) without any error.
SessionMotion seed_motion() {
  SessionMotion m;
  m.dp_poses = 66;
  m.ie_poses = 41;
  return m;
}

ProtocolErrors no_errors(double sigma) {
  ProtocolErrors e;
  e.noise = NoiseModel::gaussian(sigma);
  return e;
}

constexpr SubjectSpec kModelSubject{0.0, 0.0};

AnkleSession draw(const ProtocolErrors& errors, const SessionMotion& motion = seed_motion(),
                  const SubjectSpec& subject = kModelSubject, std::uint64_t trial = 3) {
  SessionEngines engines = session_engines(11, 7, trial);
  return make_ankle_session(AnkleParameters::dul_johnson(), subject, ClusterSpec{}, motion, errors,
                            engines);
}

TEST(AnkleSession, ZeroErrorsReproduceTheIdealProtocolBitForBit) {
  const ProtocolErrors errors = no_errors(0.4);
  const AnkleSession s = draw(errors);
  Engine engine = trial_engine(11, 7, 3);  // the measurement stream of session_engines
  const AnkleTrial ideal =
      make_ankle_trial(AnkleModel(), AnkleProtocolSpec::simulated(), errors.noise, engine);
  ASSERT_EQ(s.dp_arc.points.cols(), ideal.dp.points.cols());
  ASSERT_EQ(s.ie_arc.points.cols(), ideal.ie.points.cols());
  EXPECT_TRUE((s.dp_arc.points.array() == ideal.dp.points.array()).all());
  EXPECT_TRUE((s.ie_arc.points.array() == ideal.ie.points.array()).all());
  EXPECT_TRUE((s.dp_arc.true_points.array() == ideal.dp.true_points.array()).all());
  EXPECT_TRUE((s.dp_arc.truth.center.array() == ideal.dp.truth.center.array()).all());
  EXPECT_EQ(s.ie_arc.truth.radius, ideal.ie.truth.radius);
  EXPECT_TRUE((s.true_stj.direction.array() == ideal.true_stj.direction.array()).all());
  EXPECT_EQ(s.true_uaj_to_stj.a, ideal.true_uaj_to_stj.a);
  EXPECT_EQ(s.true_uaj_stj_angle_deg, ideal.true_uaj_stj_angle_deg);
}

TEST(AnkleSession, DrawsAreIndependentOfThreads) {
  ProtocolErrors errors = no_errors(0.4);
  errors.leakage_deg = 5.0;
  errors.leakage = ProtocolErrors::Leakage::random;
  errors.shank_rotation_deg = 5.0;
  errors.sta_mm = 4.0;
  constexpr int kTrials = 8;
  std::vector<AnkleSession> serial, parallel(kTrials);
  for (int t = 0; t < kTrials; ++t) serial.push_back(draw(errors, seed_motion(), {}, t));
  std::vector<std::thread> threads;
  for (int t = kTrials - 1; t >= 0; --t) {
    threads.emplace_back([&, t] { parallel[t] = draw(errors, seed_motion(), {}, t); });
  }
  for (auto& th : threads) th.join();
  for (int t = 0; t < kTrials; ++t) {
    EXPECT_TRUE(
        (serial[t].combined.digitizer.array() == parallel[t].combined.digitizer.array()).all());
    EXPECT_TRUE(
        (serial[t].ie.foot_markers[2].array() == parallel[t].ie.foot_markers[2].array()).all());
    EXPECT_TRUE(
        (serial[t].subject.stj_direction.array() == parallel[t].subject.stj_direction.array())
            .all());
  }
}

TEST(AnkleSession, DriftLeakageHasTheAskedAmplitude) {
  ProtocolErrors errors = no_errors(0.0);
  errors.leakage_deg = 5.0;
  const AnkleSession s = draw(errors);
  // DP arc: θie drifts from the held 0° to 5°; IE arc: θdp from 0° to 5°.
  EXPECT_EQ(s.dp.ie_deg(0), 0.0);
  EXPECT_NEAR(s.dp.ie_deg(65), 5.0, 1e-14);
  EXPECT_NEAR(s.ie.dp_deg.maxCoeff(), 5.0, 1e-14);
  // The digitized point follows the leaked pose.
  const AnkleModel model;
  EXPECT_LT((s.dp_arc.true_points.col(65) - model.marker({30.0, 5.0})).norm(), 1e-9);
  // The truth stays the joint axis at the nominal held angle.
  EXPECT_LT((s.true_stj.direction - model.stj(0.0).direction).norm(), 1e-15);
}

TEST(AnkleSession, RandomLeakageIsUniformOnTheAmplitude) {
  ProtocolErrors errors = no_errors(0.0);
  errors.leakage_deg = 10.0;
  errors.leakage = ProtocolErrors::Leakage::random;
  SessionMotion motion = seed_motion();
  motion.dp_poses = 1200;
  const AnkleSession s = draw(errors, motion);
  const Eigen::ArrayXd dev = s.dp.ie_deg.array();
  EXPECT_LE(dev.abs().maxCoeff(), 10.0);
  // Uniform on ±L: sd L/√3 = 5.77°; the sample sd of 1200 draws has a relative SE of ~2 %,
  // so ±10 % is 5 SE.
  const double sd = std::sqrt((dev - dev.mean()).square().mean());
  EXPECT_NEAR(sd, 10.0 / std::sqrt(3.0), 0.1 * 10.0 / std::sqrt(3.0));
  EXPECT_NEAR(dev.mean(), 0.0, 0.6);  // 5 SE of the mean (5.77/√1200 = 0.17)
}

TEST(AnkleSession, SoftTissueArtefactHasTheAskedPeakAndSparesTheDigitizer) {
  ProtocolErrors rigid = no_errors(0.0);
  rigid.shank_rotation_deg = 4.0;  // the artefact is measured in the moving segment
  ProtocolErrors skin = rigid;
  skin.sta_mm = 7.0;
  const AnkleSession a = draw(rigid);
  const AnkleSession b = draw(skin);
  const std::vector<std::pair<const MotionRecording*, const MotionRecording*>> motions{
      {&a.dp, &b.dp}, {&a.ie, &b.ie}, {&a.combined, &b.combined}};
  for (const auto& [r, s] : motions) {
    ASSERT_EQ(r->true_foot_markers.size(), 4u);
    for (std::size_t m = 0; m < r->true_foot_markers.size(); ++m) {
      const double foot =
          (s->true_foot_markers[m] - r->true_foot_markers[m]).colwise().norm().maxCoeff();
      const double shank =
          (s->true_shank_markers[m] - r->true_shank_markers[m]).colwise().norm().maxCoeff();
      EXPECT_NEAR(foot, 7.0, 1e-9);
      EXPECT_NEAR(shank, 7.0, 1e-9);
    }
    EXPECT_TRUE((s->true_digitizer.array() == r->true_digitizer.array()).all());
  }
}

TEST(AnkleSession, PlatesAreRigidWithoutArtefact) {
  ProtocolErrors errors = no_errors(0.0);
  errors.shank_rotation_deg = 8.0;
  errors.shank_translation_mm = 10.0;
  const AnkleSession s = draw(errors);
  for (const auto* markers : {&s.combined.true_foot_markers, &s.combined.true_shank_markers}) {
    const auto& x = *markers;
    // Opposite corners of the square plate are one diameter (60 mm) apart at every pose.
    for (Eigen::Index k = 0; k < x[0].cols(); ++k) {
      EXPECT_NEAR((x[0].col(k) - x[2].col(k)).norm(), 60.0, 1e-9);
      EXPECT_NEAR((x[1].col(k) - x[3].col(k)).norm(), 60.0, 1e-9);
      EXPECT_NEAR((x[0].col(k) - x[1].col(k)).norm(), 60.0 / std::sqrt(2.0), 1e-9);
    }
  }
}

TEST(AnkleSession, ShankMotionPeaksMidMotionAndIsZeroAtTheFirstPose) {
  ProtocolErrors errors = no_errors(0.0);
  errors.shank_rotation_deg = 6.0;
  errors.shank_translation_mm = 9.0;
  SessionMotion motion = seed_motion();
  motion.ie_poses = 21;  // odd: the peak s_k = 1 falls on pose 10
  const AnkleSession s = draw(errors, motion);
  EXPECT_TRUE(s.ie.lab_T_shank[0].matrix().isIdentity(0.0));
  const Transform3& mid = s.ie.lab_T_shank[10];
  EXPECT_NEAR(Eigen::AngleAxisd(mid.linear()).angle(), 6.0 * kRadiansPerDegree, 1e-12);
  // The pivot (UAJ point) moves by the translation only.
  const Eigen::Vector3d pivot = AnkleModel().uaj().point;
  EXPECT_NEAR((mid * pivot - pivot).norm(), 9.0, 1e-9);
  for (const auto& pose : s.ie.lab_T_shank) {
    EXPECT_LE(Eigen::AngleAxisd(pose.linear()).angle(), 6.0 * kRadiansPerDegree + 1e-12);
  }
}

TEST(AnkleSession, DigitizerReplacementHasTheAskedSpread) {
  ProtocolErrors exact = no_errors(0.0);
  ProtocolErrors replaced = exact;
  replaced.digitizer_replacement_mm = 0.5;
  SessionMotion motion = seed_motion();
  motion.dp_poses = 1500;
  const AnkleSession a = draw(exact, motion);
  const AnkleSession b = draw(replaced, motion);
  // Rigid motions keep lengths: the per-pose offset has 3 coordinates of sd 0.5 mm, so
  // E|d|² = 0.75 mm²; 1500 poses give a relative SE of ~2 % on the mean square.
  const double ms = (b.dp.true_digitizer - a.dp.true_digitizer).colwise().squaredNorm().mean();
  EXPECT_NEAR(ms, 0.75, 0.1 * 0.75);
}

TEST(AnkleSession, SubjectsSpreadAsIsmanAndInman) {
  const AnkleParameters nominal = AnkleParameters::dul_johnson();
  const double t0 = std::asin(nominal.uaj_direction.normalized().x());
  const double e0 = std::asin(nominal.stj_direction.normalized().x());
  constexpr int kSubjects = 2000;
  double st = 0.0, se = 0.0, ss = 0.0;
  for (int i = 0; i < kSubjects; ++i) {
    Engine engine = trial_engine(5, 0, static_cast<std::uint64_t>(i));
    const AnkleParameters p = draw_subject(nominal, SubjectSpec{}, engine);
    st += std::pow((std::asin(p.uaj_direction.x()) - t0) / kRadiansPerDegree, 2);
    se += std::pow((std::asin(p.stj_direction.x()) - e0) / kRadiansPerDegree, 2);
    ss += std::pow(p.marker_from_pf.norm() / nominal.marker_from_pf.norm() - 1.0, 2);
  }
  // Sample sds of 2000 normal draws: relative SE 1.6 %; ±8 % is 5 SE.
  EXPECT_NEAR(std::sqrt(st / kSubjects), 4.0, 0.08 * 4.0);
  EXPECT_NEAR(std::sqrt(se / kSubjects), 9.0, 0.08 * 9.0);
  EXPECT_NEAR(std::sqrt(ss / kSubjects), 0.05, 0.08 * 0.05);
  // Zero spread keeps the model exactly.
  Engine engine(1);
  const AnkleParameters same = draw_subject(nominal, kModelSubject, engine);
  EXPECT_TRUE((same.stj_direction.array() == nominal.stj_direction.array()).all());
  EXPECT_TRUE((same.marker_from_pf.array() == nominal.marker_from_pf.array()).all());
}

TEST(AnkleSession, CombinedMotionCoversBothJoints) {
  const AnkleSession s = draw(no_errors(0.0));
  EXPECT_NEAR(s.combined.dp_deg.maxCoeff(), 30.0, 1e-12);
  EXPECT_NEAR(s.combined.dp_deg.minCoeff(), -40.0, 1e-12);
  EXPECT_NEAR(s.combined.ie_deg.maxCoeff(), 20.0, 1e-12);
  EXPECT_NEAR(s.combined.ie_deg.minCoeff(), -20.0, 1e-12);
}

TEST(AnkleSession, InvalidSpecsGiveNaNPointsAndAReason) {
  ProtocolErrors errors = no_errors(0.4);
  errors.sta_mm = -1.0;
  EXPECT_FALSE(validate(errors).empty());
  const AnkleSession s = draw(errors);
  EXPECT_TRUE(s.dp_arc.points.array().isNaN().all());
  EXPECT_TRUE(s.combined.foot_markers[0].array().isNaN().all());
  SessionMotion motion;
  motion.ie_rom_deg = 0.0;
  EXPECT_FALSE(validate(motion).empty());
  ClusterSpec plate;
  plate.markers = 0;
  EXPECT_FALSE(validate(plate).empty());
  EXPECT_FALSE(validate(SubjectSpec{-1.0, 0.0}).empty());
  EXPECT_TRUE(validate(SessionMotion{}).empty());
}

}  // namespace
}  // namespace arcid::gen
