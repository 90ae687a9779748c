// The JSON codec: what identify writes reads back unchanged (through text), and the patient-axes
// reader requires the sole frame of axes in the digitizer's frame.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

#include "arcid/interchange/json_codec.hpp"

namespace arcid::interchange {
namespace {

// A marker turned about two skew axes (UAJ, then STJ at neutral), mm, with a little
// deterministic scatter so that the uncertainties are finite.
struct Arcs {
  Eigen::Matrix3Xd dp{3, 25};
  Eigen::Matrix3Xd ie{3, 25};
};

Arcs two_arcs() {
  const Eigen::Vector3d marker(60, 30, 20);
  const Eigen::Vector3d uaj_point(0, 0, 0), uaj_dir = Eigen::Vector3d(0.1, 1, 0).normalized();
  const Eigen::Vector3d stj_point(10, 0, -30),
      stj_dir = Eigen::Vector3d(0.5, 0.2, 0.8).normalized();
  Arcs a;
  for (int i = 0; i < 25; ++i) {
    const double q = -0.5 + i / 24.0;
    const Eigen::Vector3d wobble(1e-3 * std::sin(7.0 * i), 1e-3 * std::cos(5.0 * i),
                                 1e-3 * std::sin(3.0 * i + 1));
    a.dp.col(i) = uaj_point + Eigen::AngleAxisd(q, uaj_dir) * (marker - uaj_point) + wobble;
    a.ie.col(i) = stj_point + Eigen::AngleAxisd(q, stj_dir) * (marker - stj_point) - wobble;
  }
  return a;
}

TEST(JsonCodec, IdentificationReadsBackThroughText) {
  const Arcs a = two_arcs();
  const TwoAxisIdentification id = identify_two_axes(a.dp, a.ie);
  ASSERT_EQ(id.summary.status, FitStatus::ok);
  const Json written =
      identification_to_json(id, {"svd", "geometric3d", a.dp, a.ie, LengthUnit::mm});
  EXPECT_EQ(written.at("length_unit"), "mm");
  const TwoAxisIdentification back = identification_from_json(Json::parse(written.dump(2)));
  EXPECT_EQ(back.summary.status, FitStatus::ok);
  // nlohmann-json prints the shortest round-trip form: every number comes back bit for bit,
  // up to the degree conversion (one rounding each way).
  EXPECT_EQ(back.uaj.axis.point, id.uaj.axis.point);
  EXPECT_EQ(back.stj.axis.direction, id.stj.axis.direction);
  EXPECT_EQ(back.distance, id.distance);
  EXPECT_NEAR(back.angle, id.angle, 4e-16 * id.angle);
  EXPECT_EQ(back.neutral_marker, id.neutral_marker);
  for (std::size_t r = 0; r < 2; ++r) {
    EXPECT_EQ(back.dh[r].a, id.dh[r].a);
    EXPECT_EQ(back.dh[r].d, id.dh[r].d);
    EXPECT_NEAR(back.dh[r].alpha, id.dh[r].alpha, 1e-15);
    EXPECT_EQ(back.dh_sd[r].a, id.dh_sd[r].a);
  }
  EXPECT_EQ(back.uaj.observability.singular_values, id.uaj.observability.singular_values);
  EXPECT_EQ(back.stj.observability.rank, 6);
  EXPECT_EQ(back.stj.observability.o4, id.stj.observability.o4);
}

TEST(JsonCodec, AFailedIdentificationWritesNullsThatReadBackAsNaN) {
  Eigen::Matrix3Xd line(3, 5);
  for (int i = 0; i < 5; ++i) line.col(i) = Eigen::Vector3d(1, 2, 3) * i;
  const Arcs a = two_arcs();
  const TwoAxisIdentification id = identify_two_axes(line, a.ie);
  const Json written = identification_to_json(id, {"svd", "geometric3d", line, a.ie, {}});
  EXPECT_EQ(written.at("length_unit"), "input");
  const Json text = Json::parse(written.dump());  // NaN is printed as null
  EXPECT_TRUE(text.at("dh").at("rows")[0].at("a").is_null());
  const TwoAxisIdentification back = identification_from_json(text);
  EXPECT_EQ(back.summary.status, FitStatus::degenerate_input);
  EXPECT_FALSE(back.summary.output_written);
  EXPECT_TRUE(std::isnan(back.dh[0].a));
}

TEST(JsonCodec, PatientAxesOfAnIdentificationNeedTheSoleFrame) {
  const Arcs a = two_arcs();
  const TwoAxisIdentification id = identify_two_axes(a.dp, a.ie);
  const Json doc = identification_to_json(id, {"svd", "geometric3d", a.dp, a.ie, LengthUnit::m});
  MeasuredPatientAxes m = patient_axes_from_json(doc, LengthUnit::mm);
  EXPECT_EQ(m.unit, LengthUnit::m);  // from identify's length_unit
  EXPECT_FALSE(m.in_sole_frame);
  EXPECT_THROW(patient_axes_in_sole_frame(m), std::invalid_argument);
  const Eigen::Isometry3d t =
      Eigen::Translation3d(0.1, 0.2, -0.3) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX());
  Json frame = {{"sole_T_input", Json::array()}};
  for (int r = 0; r < 4; ++r) {
    frame["sole_T_input"].push_back(to_json_array(t.matrix().row(r)));
  }
  set_sole_frame_from_json(m, frame);
  const PatientAxes p = patient_axes_in_sole_frame(m);
  EXPECT_TRUE(p.uaj.point.isApprox(t * id.uaj.axis.point, 1e-15));
  EXPECT_TRUE(p.stj.direction.isApprox(t.linear() * id.stj.axis.direction, 1e-15));
}

TEST(JsonCodec, PatientAxesUnitsAndMalformedBlocks) {
  Json doc = {{"axes",
               {{"uaj", {{"point", {1, 2, 3}}, {"direction", {0, 1, 0}}}},
                {"stj", {{"point", {4, 5, 6}}, {"direction", {0, 0, 1}}}}}},
              {"reference_frame", "sole"}};
  EXPECT_EQ(patient_axes_from_json(doc, LengthUnit::in).unit, LengthUnit::in);
  EXPECT_TRUE(patient_axes_from_json(doc, LengthUnit::in).in_sole_frame);
  doc["units"] = "m";
  EXPECT_EQ(patient_axes_from_json(doc, LengthUnit::mm).unit, LengthUnit::m);
  doc["units"] = "cm";
  EXPECT_THROW(patient_axes_from_json(doc, LengthUnit::mm), std::invalid_argument);
  doc.erase("units");
  doc["axes"]["stj"]["point"] = {4, 5};
  try {
    patient_axes_from_json(doc, LengthUnit::mm);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "axes.stj.point must be [x, y, z]");
  }
  MeasuredPatientAxes m;
  EXPECT_THROW(set_sole_frame_from_json(m, Json{{"heel", {0, 0, 0}}}), std::invalid_argument);
}

TEST(JsonCodec, DesignCheckReadsBack) {
  DesignCheckOptions o;
  o.step_deg = 5.0;
  const RobotGeometry g = seed_robot_geometry();
  const DesignCheck c = run_design_check(g, o);
  const DesignCheck back =
      design_check_from_json(Json::parse(design_check_to_json(c, g, o).dump()));
  EXPECT_EQ(back.poses, c.poses);
  EXPECT_EQ(back.leg_length.lo, c.leg_length.lo);
  EXPECT_EQ(back.seed_min_actuator_force, c.seed_min_actuator_force);
  EXPECT_EQ(back.at_a_omega_max.theta_dp_deg, c.at_a_omega_max.theta_dp_deg);
  EXPECT_EQ(back.constrained_min_actuator_force, c.constrained_min_actuator_force);  // +inf
  EXPECT_EQ(back.singular_inside_workspace, c.singular_inside_workspace);
  ASSERT_EQ(back.settings.size(), c.settings.size());
  EXPECT_EQ(back.settings[0].crossing_theta_dp_deg, c.settings[0].crossing_theta_dp_deg);
  EXPECT_EQ(back.settings[2].min_sigma, c.settings[2].min_sigma);
}

TEST(JsonCodec, ObservabilityReadsBack) {
  Observability o;
  o.singular_values = Eigen::Vector3d(3.0, 2.0, 0.5);
  o.rank = 3;
  o.condition_number = 6.0;
  o.o1 = 0.1;
  o.o2 = 0.2;
  o.o3 = 0.3;
  o.o4 = 0.4;
  o.o5 = std::nan("");
  const Observability back =
      observability_from_json(Json::parse(observability_to_json(o, "J").dump()), "o");
  EXPECT_EQ(back.singular_values, o.singular_values);
  EXPECT_EQ(back.rank, 3);
  EXPECT_EQ(back.o4, 0.4);
  EXPECT_TRUE(std::isnan(back.o5));
}

}  // namespace
}  // namespace arcid::interchange
