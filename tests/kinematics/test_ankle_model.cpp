#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "arcid/core/units.hpp"
#include "arcid/kinematics/ankle/model.hpp"
#include "eigen_assert.hpp"

namespace arcid {
namespace {

// Chains of 4×4 products with lengths ≤ 600 mm: rounding stays far below 1e-9 mm / rad.
constexpr double kTight = 1e-9;

double deg(double rad) { return rad / kRadiansPerDegree; }

TEST(AnkleModel, AnglesBetweenAxesMatchTheSeed) {
  const AnkleModel model;
  // The seed prints 38.23° and 60.21°; docs/kinematics.md §1.2 recovers 38.227° and 60.217° (the
  // seed truncates the second), so allow one unit of the seed's last digit.
  EXPECT_NEAR(model.knee_uaj_angle_deg(), 38.23, 0.01);
  EXPECT_NEAR(model.uaj_stj_angle_deg(), 60.21, 0.01);
}

TEST(AnkleModel, DhRowsMatchTheTableOfKinematicsSection14) {
  // docs/kinematics.md §1.4 (L = 450 mm). That table comes from the unrounded fit; the instance
  // here uses the 5-digit directions and 0.1 mm positions of 1.2-1.3, which moves the rows by up to
  // 0.004° and 0.02 mm.
  const AnkleModel model;
  const std::array<std::array<double, 4>, 3> table{{{-11.929, 117.79, 381.45, -141.775},
                                                    {10.432, 152.04, 56.24, 60.221},
                                                    {-77.331, 8.44, 7.26, 0.0}}};
  ASSERT_EQ(model.dh_chain().links.size(), 3u);
  EXPECT_EQ(model.dh_chain().links[0].joint, JointType::fixed);
  for (int i = 0; i < 3; ++i) {
    const DhParameters& p = model.dh_chain().links[i].parameters;
    SCOPED_TRACE(i);
    EXPECT_NEAR(deg(p.theta), table[i][0], 0.005);
    EXPECT_NEAR(p.d, table[i][1], 0.03);
    EXPECT_NEAR(p.a, table[i][2], 0.03);
    EXPECT_NEAR(deg(p.alpha), table[i][3], 0.005);
  }
}

TEST(AnkleModel, StandingPose) {
  const AnkleModel model;
  const Transform3 T = model.shank_T_foot({});
  ARCID_EXPECT_NEAR(T.linear(), Eigen::Matrix3d::Identity(), kTight);
  ARCID_EXPECT_NEAR(model.p_f({}), Eigen::Vector3d(450, 0, 0), kTight);
  ARCID_EXPECT_NEAR(model.marker({}), Eigen::Vector3d(450, -140, 0), kTight);
}

TEST(AnkleModel, ChainEqualsRotationsAboutTheAxes) {
  // shank_T_foot(θdp, θie) = Rot(UAJ, θdp)·Rot(STJ at standing, θie)·shank_T_foot(0, 0).
  for (FootSide side : {FootSide::right, FootSide::left}) {
    AnkleParameters p = AnkleParameters::dul_johnson();
    p.side = side;
    const AnkleModel model(p);
    for (const AnkleAngles a :
         {AnkleAngles{-40, -20}, AnkleAngles{30, 20}, AnkleAngles{12.5, -7}}) {
      const Transform3 expected = rotation_about_line(model.uaj(), a.dp_deg * kRadiansPerDegree) *
                                  rotation_about_line(model.stj(0), a.ie_deg * kRadiansPerDegree) *
                                  model.shank_T_foot({});
      ARCID_EXPECT_NEAR(model.shank_T_foot(a).matrix(), expected.matrix(), kTight);
      const Eigen::Vector2d q(a.dp_deg * kRadiansPerDegree, a.ie_deg * kRadiansPerDegree);
      ARCID_EXPECT_NEAR(forward_kinematics(standard_to_modified(model.dh_chain()), q).matrix(),
                        expected.matrix(), kTight);
      // The talus carries the STJ: at θdp it is the standing STJ turned about the UAJ.
      const Transform3 turn = rotation_about_line(model.uaj(), a.dp_deg * kRadiansPerDegree);
      const Axis3 stj = model.stj(a.dp_deg);
      ARCID_EXPECT_NEAR(stj.direction, turn.linear() * model.stj(0).direction, kTight);
      const Eigen::Vector3d w = stj.point - turn * model.stj(0).point;
      EXPECT_NEAR((w - stj.direction * stj.direction.dot(w)).norm(), 0.0, kTight);
    }
  }
}

TEST(AnkleModel, SeedSignConventions) {
  const AnkleModel model;
  // Dorsiflexion lifts the forefoot marker (x points down); plantarflexion lowers it.
  EXPECT_LT(model.marker({20, 0}).x(), model.marker({}).x() - 10);
  EXPECT_GT(model.marker({-20, 0}).x(), model.marker({}).x() + 10);
  // Eversion turns the sole outward: the lateral border (−z for the right foot) rises relative
  // to the medial border.
  const Eigen::Vector3d lateral(0, 0, -30), medial(0, 0, 30);
  const Transform3 everted = model.shank_T_foot({0, 15});
  EXPECT_LT((everted * lateral).x(), (everted * medial).x() - 5);
  const Transform3 inverted = model.shank_T_foot({0, -15});
  EXPECT_GT((inverted * lateral).x(), (inverted * medial).x() + 5);
}

TEST(AnkleModel, OrientationRangesReproduceTable2) {
  // Table 2 (seed) on a 0.5° grid of the full input ranges; the extremes lie on the boundary of
  // the input box, which the grid contains. docs/kinematics.md §1.2: model − table ≤ 0.005°.
  const AnkleModel model;
  std::array<double, 3> lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  for (double dp = -40; dp <= 30; dp += 0.5) {
    for (double ie = -20; ie <= 20; ie += 0.5) {
      const RollPitchYaw r = model.foot_rpy_deg({dp, ie});
      const std::array<double, 3> v{r.roll, r.pitch, r.yaw};
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], v[k]);
        hi[k] = std::max(hi[k], v[k]);
      }
    }
  }
  const std::array<double, 3> seed_lo{-20.71, -39.95, -25.34}, seed_hi{9.84, 36.63, 37.15};
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE(k);
    EXPECT_NEAR(lo[k], seed_lo[k], 0.005);
    EXPECT_NEAR(hi[k], seed_hi[k], 0.005);
  }
}

TEST(AnkleModel, PositionRangesReproduceTable1) {
  // Table 1 (seed) in its axes: X = −y (anterior), Y = +z (medial), Z = −x (up), relative to P_f
  // at standing (docs/kinematics.md §1.3). The stated agreement is 1.4 mm; the positions of 1.3 are
  // rounded to 0.1 mm, so the bound is 1.4 mm plus that rounding.
  const AnkleModel model;
  const Eigen::Vector3d p0 = model.p_f({});
  std::array<double, 3> lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  for (double dp = -40; dp <= 30; dp += 0.5) {
    for (double ie = -20; ie <= 20; ie += 0.5) {
      const Eigen::Vector3d d = model.p_f({dp, ie}) - p0;
      const std::array<double, 3> v{-d.y(), d.z(), -d.x()};
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], v[k]);
        hi[k] = std::max(hi[k], v[k]);
      }
    }
  }
  const std::array<double, 3> seed_lo{-33.5, -19.6, -2.8}, seed_hi{22.4, 22.0, 14.4};
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE(k);
    EXPECT_NEAR(lo[k], seed_lo[k], 1.45);
    EXPECT_NEAR(hi[k], seed_hi[k], 1.45);
  }
}

TEST(AnkleModel, LeftFootIsTheMirrorImageOfTheRight) {
  const AnkleModel right;
  AnkleParameters p = AnkleParameters::dul_johnson();
  p.side = FootSide::left;
  const AnkleModel left(p);
  const Eigen::Matrix3d M = sagittal_mirror();
  EXPECT_NEAR(left.knee_uaj_angle_deg(), right.knee_uaj_angle_deg(), kTight);
  EXPECT_NEAR(left.uaj_stj_angle_deg(), right.uaj_stj_angle_deg(), kTight);
  for (const AnkleAngles a : {AnkleAngles{-40, -20}, AnkleAngles{30, 20}, AnkleAngles{-5, 11}}) {
    ARCID_EXPECT_NEAR(left.p_f(a), M * right.p_f(a), kTight);
    ARCID_EXPECT_NEAR(left.marker(a), M * right.marker(a), kTight);
    ARCID_EXPECT_NEAR(left.shank_T_foot(a).linear(), M * right.shank_T_foot(a).linear() * M,
                      kTight);
    // Mirrored rotations keep the anatomical sign with the direction −M·u.
    ARCID_EXPECT_NEAR(left.stj(a.dp_deg).direction, -M * right.stj(a.dp_deg).direction, kTight);
    const RollPitchYaw l = left.foot_rpy_deg(a), r = right.foot_rpy_deg(a);
    EXPECT_NEAR(l.roll, -r.roll, 1e-9);
    EXPECT_NEAR(l.pitch, -r.pitch, 1e-9);
    EXPECT_NEAR(l.yaw, r.yaw, 1e-9);
  }
  ARCID_EXPECT_NEAR(left.uaj().direction, -M * right.uaj().direction, kTight);
  // Mirrored D-H rows: (θ, −d, a, −α).
  for (std::size_t i = 0; i < 3; ++i) {
    const DhParameters& l = left.dh_chain().links[i].parameters;
    const DhParameters& r = right.dh_chain().links[i].parameters;
    EXPECT_EQ(l.theta, r.theta);
    EXPECT_EQ(l.d, -r.d);
    EXPECT_EQ(l.a, r.a);
    EXPECT_EQ(l.alpha, -r.alpha);
  }
}

TEST(AnkleModel, UajToStjRowIsTheChainRowAtThePose) {
  const AnkleModel model;
  const DhParameters row = model.uaj_to_stj(10.0);
  EXPECT_NEAR(row.theta, model.dh_chain().links[1].parameters.theta + 10.0 * kRadiansPerDegree,
              kTight);
  // a is the common-normal distance of the two axis lines; α their signed angle.
  const CommonNormal cn = common_normal(model.uaj(), model.stj(10.0));
  EXPECT_NEAR(row.a, cn.distance, kTight);
  EXPECT_NEAR(std::abs(row.alpha), cn.angle, kTight);
}

TEST(AnkleModel, ShankLengthMovesOnlyTheKneeRowAndTheUajOffset) {
  // docs/kinematics.md §1.4 says only row 1 depends on L; d of the UAJ row does too, because the
  // foot of the knee–UAJ common normal slides along the UAJ when the UAJ moves along x.
  AnkleParameters p = AnkleParameters::dul_johnson();
  p.shank_length = 400.0;
  const AnkleModel shorter(p);
  const AnkleModel nominal;
  for (std::size_t i = 1; i < 3; ++i) {
    const DhParameters& s = shorter.dh_chain().links[i].parameters;
    const DhParameters& n = nominal.dh_chain().links[i].parameters;
    EXPECT_NEAR(s.theta, n.theta, kTight);
    if (i == 2) {
      EXPECT_NEAR(s.d, n.d, kTight);
    }
    EXPECT_NEAR(s.a, n.a, kTight);
    EXPECT_NEAR(s.alpha, n.alpha, kTight);
  }
  ARCID_EXPECT_NEAR(Eigen::Vector3d(shorter.p_f({20, 10}) - Eigen::Vector3d(400, 0, 0)),
                    Eigen::Vector3d(nominal.p_f({20, 10}) - Eigen::Vector3d(450, 0, 0)), kTight);
}

}  // namespace
}  // namespace arcid
