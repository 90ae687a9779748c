#include <gtest/gtest.h>

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/uniform_real_distribution.hpp>
#include <cmath>
#include <numbers>

#include "arcid/kinematics/dh_chain.hpp"
#include "arcid/kinematics/transform.hpp"
#include "arcs.hpp"
#include "eigen_assert.hpp"

namespace arcid {
namespace {

using std::numbers::pi;

// Products of a few rotations and translations of size ≤ 1e3 lose a few ulps each.
constexpr double kTight = 1e-12;

DhParameters random_row(boost::random::mt19937_64& rng) {
  boost::random::uniform_real_distribution<double> angle(-pi, pi), length(-2.0, 2.0);
  return DhParameters{angle(rng), length(rng), length(rng), angle(rng)};
}

TEST(DhLink, StandardMatchesHandComputedMatrix) {
  // Spong / KDL Frame::DH: [[cθ, −sθcα, sθsα, a cθ], [sθ, cθcα, −cθsα, a sθ], [0, sα, cα, d]].
  const double th = 0.7, d = 1.3, a = -0.4, al = -1.1;
  Eigen::Matrix4d expected;
  expected << std::cos(th), -std::sin(th) * std::cos(al), std::sin(th) * std::sin(al),
      a * std::cos(th), std::sin(th), std::cos(th) * std::cos(al), -std::cos(th) * std::sin(al),
      a * std::sin(th), 0, std::sin(al), std::cos(al), d, 0, 0, 0, 1;
  const DhLink link{DhParameters{th - 0.2, d, a, al}, JointType::revolute};
  ARCID_EXPECT_NEAR(link_transform(link, DhConvention::standard, 0.2).matrix(), expected, kTight);
}

TEST(DhLink, ModifiedMatchesHandComputedMatrix) {
  // Craig: Rx(α)·Tx(a)·Rz(θ)·Tz(d) =
  // [[cθ, −sθ, 0, a], [sθcα, cθcα, −sα, −d sα], [sθsα, cθsα, cα, d cα]].
  const double th = -0.3, d = 0.9, a = 2.1, al = 0.6;
  Eigen::Matrix4d expected;
  expected << std::cos(th), -std::sin(th), 0, a, std::sin(th) * std::cos(al),
      std::cos(th) * std::cos(al), -std::sin(al), -d * std::sin(al), std::sin(th) * std::sin(al),
      std::cos(th) * std::sin(al), std::cos(al), d * std::cos(al), 0, 0, 0, 1;
  const DhLink link{DhParameters{th, d - 0.5, a, al}, JointType::prismatic};
  ARCID_EXPECT_NEAR(link_transform(link, DhConvention::modified, 0.5).matrix(), expected, kTight);
}

TEST(DhLink, FixedRowIgnoresTheVariable) {
  const DhLink link{DhParameters{0.1, 0.2, 0.3, 0.4}, JointType::fixed};
  ARCID_EXPECT_NEAR(link_transform(link, DhConvention::standard, 5.0).matrix(),
                    dh_standard(link.parameters).matrix(), 0.0);
}

// A random chain of revolute joints with a fixed row and a tool.
DhChain random_chain(boost::random::mt19937_64& rng) {
  DhChain chain;
  chain.links = {DhLink{random_row(rng), JointType::fixed}, DhLink{random_row(rng)},
                 DhLink{random_row(rng)}, DhLink{random_row(rng)}};
  chain.base_T_first = dh_standard(random_row(rng));
  chain.last_T_tool = dh_standard(random_row(rng));
  return chain;
}

TEST(DhChain, ForwardKinematicsIsTheProductOfRotationsAboutTheZeroPoseAxes) {
  // Product of exponentials: base_T_tool(q) = Π_i Rot(axis_i at q = 0, q_i) · base_T_tool(0),
  // where axis_i is z of the frame before joint i. An independent composition of the same motion.
  boost::random::mt19937_64 rng(test::seed_for("DhChain.PoE"));
  boost::random::uniform_real_distribution<double> angle(-pi, pi);
  for (int trial = 0; trial < 20; ++trial) {
    const DhChain chain = random_chain(rng);
    ASSERT_EQ(dof(chain), 3);
    const std::vector<Transform3> zero = chain_frames(chain, Eigen::Vector3d::Zero());
    const Eigen::Vector3d q(angle(rng), angle(rng), angle(rng));
    Transform3 expected = Transform3::Identity();
    for (int j = 0; j < 3; ++j) {
      const Transform3& before_joint = zero[j + 1];  // frame whose z is movable joint j
      expected =
          expected * rotation_about_line(
                         Axis3{before_joint.translation(), before_joint.linear().col(2)}, q(j));
    }
    expected = expected * zero.back() * chain.last_T_tool;
    ARCID_EXPECT_NEAR(forward_kinematics(chain, q).matrix(), expected.matrix(), kTight);
  }
}

TEST(DhChain, ModifiedFormOfAStandardChainHasTheSameForwardKinematics) {
  boost::random::mt19937_64 rng(test::seed_for("DhChain.Modified"));
  boost::random::uniform_real_distribution<double> angle(-pi, pi);
  for (int trial = 0; trial < 20; ++trial) {
    const DhChain standard = random_chain(rng);
    const DhChain modified = standard_to_modified(standard);
    EXPECT_EQ(modified.convention, DhConvention::modified);
    const Eigen::Vector3d q(angle(rng), angle(rng), angle(rng));
    ARCID_EXPECT_NEAR(forward_kinematics(modified, q).matrix(),
                      forward_kinematics(standard, q).matrix(), kTight);
    // A modified frame i sits on joint axis i: its z is the standard frame i−1's z.
    const std::vector<Transform3> sf = chain_frames(standard, q);
    const std::vector<Transform3> mf = chain_frames(modified, q);
    for (std::size_t i = 1; i < sf.size(); ++i) {
      ARCID_EXPECT_NEAR(mf[i].linear().col(2), sf[i - 1].linear().col(2), kTight);
    }
  }
}

TEST(DhChain, PrismaticJointAddsToD) {
  DhChain chain;
  chain.links = {DhLink{DhParameters{0.0, 1.0, 0.0, 0.0}, JointType::prismatic}};
  const Transform3 T = forward_kinematics(chain, Eigen::VectorXd::Constant(1, 2.5));
  ARCID_EXPECT_NEAR(T.translation(), Eigen::Vector3d(0, 0, 3.5), kTight);
}

TEST(DhRowsFromAxes, RowsRebuildTheAxes) {
  // Three skew axes: the chain built from the recovered rows puts frame i's z on axis i+1.
  const std::array<Axis3, 3> axes{
      Axis3{{1, 2, 3}, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()},
      Axis3{{-2, 0, 1}, Eigen::Vector3d(-0.7, 0.1, 0.2).normalized()},
      Axis3{{0.5, 4, -1}, Eigen::Vector3d(0.1, 0.9, -0.4).normalized()}};
  const DhRowsFromAxes rows = dh_rows_from_axes(DhFrame{}, axes);
  ASSERT_EQ(rows.rows.size(), 3u);
  DhChain chain;
  for (const DhParameters& r : rows.rows) chain.links.push_back(DhLink{r, JointType::fixed});
  const std::vector<Transform3> frames = chain_frames(chain, Eigen::VectorXd());
  for (int i = 0; i < 3; ++i) {
    const Transform3& F = frames[i + 1];
    ARCID_EXPECT_NEAR(F.linear().col(2), axes[i].direction, kTight);
    const Eigen::Vector3d w = F.translation() - axes[i].point;
    EXPECT_NEAR((w - axes[i].direction * axes[i].direction.dot(w)).norm(), 0.0, kTight);
    ARCID_EXPECT_NEAR(F.translation(), rows.frames[i + 1].origin, kTight);
    ARCID_EXPECT_NEAR(F.linear().col(0), rows.frames[i + 1].x, kTight);
  }
}

TEST(DhRowToPoint, ReachesThePointWithParallelZ) {
  const DhFrame frame{{1, 1, 0}, Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 0, 0)};
  const Eigen::Vector3d target(4, 1, 2);
  const DhParameters row = dh_row_to_point(frame, target);
  EXPECT_NEAR(row.d, 3.0, kTight);
  EXPECT_NEAR(row.a, 2.0, kTight);
  EXPECT_NEAR(row.alpha, 0.0, 0.0);
  const Transform3 T = to_transform(frame) * dh_standard(row);
  ARCID_EXPECT_NEAR(T.translation(), target, kTight);
  ARCID_EXPECT_NEAR(T.linear().col(2), frame.z, kTight);
  // On the axis itself the x direction is kept.
  EXPECT_NEAR(dh_row_to_point(frame, Eigen::Vector3d(7, 1, 0)).theta, 0.0, 0.0);
}

}  // namespace
}  // namespace arcid
