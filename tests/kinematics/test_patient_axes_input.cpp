// Measured patient axes into the sole frame: the frame is required, validated and applied;
// and the design findings against the seed's values.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

#include "arcid/kinematics/robot/design_findings.hpp"
#include "arcid/kinematics/robot/patient_axes_input.hpp"

namespace arcid {
namespace {

MeasuredPatientAxes measured() {
  MeasuredPatientAxes m;
  m.axes.uaj = Axis3{Eigen::Vector3d(10, 20, 80), Eigen::Vector3d(0, 1, 0)};
  m.axes.stj = Axis3{Eigen::Vector3d(-40, 0, 10), Eigen::Vector3d(0.6, 0, 0.8)};
  m.unit = LengthUnit::mm;
  return m;
}

std::string error_of(const MeasuredPatientAxes& m) {
  try {
    patient_axes_in_sole_frame(m);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(PatientAxesInput, TheFrameIsRequiredUnlessTheInputIsTheSoleFrame) {
  MeasuredPatientAxes m = measured();
  EXPECT_NE(error_of(m).find("not the sole frame"), std::string::npos);
  m.in_sole_frame = true;
  const PatientAxes p = patient_axes_in_sole_frame(m);
  EXPECT_EQ(p.uaj.point, Eigen::Vector3d(0.01, 0.02, 0.08));  // mm → m
  EXPECT_EQ(p.stj.direction, m.axes.stj.direction);
  m.sole_T_input = Eigen::Matrix4d::Identity();
  EXPECT_NE(error_of(m).find("given twice"), std::string::npos);
}

TEST(PatientAxesInput, AppliesARigidTransformInTheInputUnit) {
  MeasuredPatientAxes m = measured();
  m.unit = LengthUnit::in;
  Eigen::Isometry3d t =
      Eigen::Translation3d(1, -2, 3) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ());
  m.sole_T_input = t.matrix();
  const PatientAxes p = patient_axes_in_sole_frame(m);
  EXPECT_TRUE(p.uaj.point.isApprox((t * m.axes.uaj.point) * 0.0254, 1e-15));
  EXPECT_TRUE(p.stj.direction.isApprox(t.linear() * m.axes.stj.direction, 1e-15));
}

TEST(PatientAxesInput, RejectsTransformsThatAreNotRigid) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  EXPECT_EQ(rigid_transform_error(m), "");
  Eigen::Matrix4d reflection = m;
  reflection(2, 2) = -1;
  EXPECT_NE(rigid_transform_error(reflection).find("reflection"), std::string::npos);
  Eigen::Matrix4d scaled = m;
  scaled(0, 0) = 1.001;
  EXPECT_NE(rigid_transform_error(scaled).find("orthonormal"), std::string::npos);
  Eigen::Matrix4d projective = m;
  projective(3, 0) = 0.5;
  EXPECT_NE(rigid_transform_error(projective).find("last row"), std::string::npos);
  Eigen::Matrix4d nan = m;
  nan(1, 3) = std::nan("");
  EXPECT_NE(rigid_transform_error(nan).find("non-finite"), std::string::npos);
  MeasuredPatientAxes p = measured();
  p.sole_T_input = scaled;
  EXPECT_NE(error_of(p).find("not a rigid transform"), std::string::npos);
}

TEST(PatientAxesInput, LandmarksDefineTheFrameOrAreRejected) {
  MeasuredPatientAxes m = measured();
  m.landmarks = SoleLandmarks{{0, 0, 5}, {200, 0, 5}, {50, 40, 5}};  // sole at z = 5 mm
  const PatientAxes p = patient_axes_in_sole_frame(m);
  EXPECT_NEAR(p.uaj.point.z(), 0.075, 1e-15);
  m.landmarks = SoleLandmarks{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
  EXPECT_NE(error_of(m).find("collinear"), std::string::npos);
}

TEST(DesignFindings, CompareWithTheSeedsValuesOnlyUnderItsRequirements) {
  DesignCheckOptions o;
  o.step_deg = 2.0;
  const DesignCheck c = run_design_check(seed_robot_geometry(), o);
  const std::vector<std::string> findings = design_findings(c, o.requirements);
  ASSERT_EQ(findings.size(), 3u);
  const SeedDesignValues seed;
  // The seed's numbers are printed from SeedDesignValues.
  const std::string seed_text = std::to_string(static_cast<int>(seed.min_actuator_force)) + " N";
  EXPECT_NE(findings[1].find("reproduces the seed's " + seed_text), std::string::npos)
      << findings[1];
  const std::vector<std::string> other = design_findings(c, DesignRequirements{150.0, 10.0});
  EXPECT_NE(other[1].find("not comparable"), std::string::npos) << other[1];
  EXPECT_NE(findings[2].find("det J_q changes sign"), std::string::npos) << findings[2];
}

}  // namespace
}  // namespace arcid
