// Robot geometry, D-H chain and position kinematics against docs/kinematics.md §2.1-2.3 and against
// independent forms of the same model.
#include <gtest/gtest.h>

#include <boost/random/mersenne_twister.hpp>
#include <boost/random/uniform_real_distribution.hpp>
#include <cmath>
#include <numbers>

#include "arcid/core/units.hpp"
#include "arcid/kinematics/dh_chain.hpp"
#include "arcid/kinematics/robot/geometry.hpp"
#include "arcid/kinematics/robot/jacobian.hpp"
#include "arcid/kinematics/robot/kinematics.hpp"
#include "eigen_assert.hpp"

namespace arcid {
namespace {

// docs/kinematics.md §2.3 prints 4 decimals: half a unit of the last place.
constexpr double kPrinted4 = 5e-5;
// and angles to 0.01° (θ°, α) or 0.001° for the neutral offsets where 2 decimals are given.
constexpr double kPrintedDeg = 0.005;

RobotGeometry geometry(StjReading reading, double d1 = 0.0483, double d2 = 0.0729) {
  RobotGeometry g = with_settings(seed_robot_geometry(), d1, d2);
  g.stj_reading = reading;
  return g;
}

TEST(RobotGeometry, StjDirectionsOfTheThreeReadings) {
  ARCID_EXPECT_NEAR(stj_direction(StjReading::literal, 23, 41),
                    Eigen::Vector3d(0.6457, 0.3907, 0.6561), kPrinted4);
  ARCID_EXPECT_NEAR(stj_direction(StjReading::elevation, 23, 41),
                    Eigen::Vector3d(0.6947, 0.2949, 0.6561), kPrinted4);
  ARCID_EXPECT_NEAR(stj_direction(StjReading::projections, 23, 41),
                    Eigen::Vector3d(0.7187, 0.3051, 0.6248), kPrinted4);
  for (StjReading r : {StjReading::literal, StjReading::elevation, StjReading::projections}) {
    const Eigen::Vector3d u = stj_direction(r, 23, 41);
    EXPECT_NEAR(u.norm(), 1.0, 1e-15);
    EXPECT_EQ(stj_reading_from_string(to_string(r)), r);
  }
  // The literal reading's defining property: the line-plane angles are the given ones.
  const Eigen::Vector3d u = stj_direction(StjReading::literal, 23, 41);
  EXPECT_NEAR(std::asin(u.y()), 23 * kRadiansPerDegree, 1e-15);
  EXPECT_NEAR(std::asin(u.z()), 41 * kRadiansPerDegree, 1e-15);
  EXPECT_FALSE(stj_reading_from_string("Q").has_value());
}

TEST(RobotGeometry, SeedDefaultsAndAxes) {
  const RobotGeometry g = seed_robot_geometry();
  EXPECT_EQ(g.stj_reading, StjReading::literal);
  EXPECT_TRUE(g.d1_range.contains(g.d1));
  EXPECT_TRUE(g.d2_range.contains(g.d2));
  const Axis3 uaj = uaj_axis(g);
  ARCID_EXPECT_NEAR(uaj.point, Eigen::Vector3d(0, 0, 0.5), 0.0);
  ARCID_EXPECT_NEAR(uaj.direction, Eigen::Vector3d(0, -1, 0), 0.0);
  const Axis3 stj = stj_axis_neutral(g);
  ARCID_EXPECT_NEAR(stj.point, Eigen::Vector3d(-0.0483, 0, 0.5 - 0.0729), 1e-16);
  ARCID_EXPECT_NEAR(stj.direction, -stj_direction(StjReading::literal, 23, 41), 0.0);
}

TEST(RobotGeometry, GrueblerMobilityIsTwoWithTheSlideLocked) {
  const RobotMobility m = robot_mobility();
  EXPECT_EQ(m.mobility, 2);
  EXPECT_EQ(m.seed_mobility, 2);
  EXPECT_EQ(m.free_slide_mobility, 3);
  EXPECT_EQ(grubler_mobility(8, 9, 14), 2);  // the seed's own count
}

struct DhTableRow {
  StjReading reading;
  double theta1_deg, d1, a1, alpha1_deg, theta2_deg, d2, a2;
};

TEST(RobotChain, RowsFromTheAxisLinesMatchKinematicsTable) {
  // docs/kinematics.md §2.3, mean D1 = 4.83 cm, D2 = 7.29 cm.
  const DhTableRow table[] = {
      {StjReading::literal, -134.54, -0.0364, 0.0167, 67.00, 21.03, 0.0621, 0.0369},
      {StjReading::elevation, -136.64, -0.0263, 0.0198, 72.85, 17.34, 0.0556, 0.0347},
      {StjReading::projections, -139.00, -0.0270, 0.0233, 72.24, 19.34, 0.0538, 0.0336},
  };
  for (const DhTableRow& t : table) {
    SCOPED_TRACE(std::string(to_string(t.reading)));
    const DhChain c = robot_chain(geometry(t.reading));
    EXPECT_NEAR(c.links[0].parameters.theta / kRadiansPerDegree, t.theta1_deg, kPrintedDeg);
    EXPECT_NEAR(c.links[0].parameters.d, t.d1, kPrinted4);
    EXPECT_NEAR(c.links[0].parameters.a, t.a1, kPrinted4);
    EXPECT_NEAR(c.links[0].parameters.alpha / kRadiansPerDegree, t.alpha1_deg, kPrintedDeg);
    EXPECT_NEAR(c.links[1].parameters.theta / kRadiansPerDegree, t.theta2_deg, kPrintedDeg);
    EXPECT_NEAR(c.links[1].parameters.d, t.d2, kPrinted4);
    EXPECT_NEAR(c.links[1].parameters.a, t.a2, kPrinted4);
    EXPECT_NEAR(c.links[1].parameters.alpha, 0.0, 1e-15);  // z₂ ∥ z₁
    // T_r is a pure rotation: O₂ = O_p.
    EXPECT_LT(c.last_T_tool.translation().norm(), 1e-15);
  }
}

TEST(RobotChain, ElevationReadingScalesWithTheSettingsAndTr) {
  const DhChain lo = robot_chain(geometry(StjReading::elevation, 0.035, 0.054));
  EXPECT_NEAR(lo.links[0].parameters.a, 0.0152, kPrinted4);
  EXPECT_NEAR(lo.links[1].parameters.d, 0.0411, kPrinted4);
  EXPECT_NEAR(lo.links[1].parameters.a, 0.0252, kPrinted4);
  const DhChain hi = robot_chain(geometry(StjReading::elevation, 0.056, 0.093));
  EXPECT_NEAR(hi.links[0].parameters.a, 0.0292, kPrinted4);
  EXPECT_NEAR(hi.links[1].parameters.d, 0.0705, kPrinted4);
  EXPECT_NEAR(hi.links[1].parameters.a, 0.0403, kPrinted4);
  Eigen::Matrix3d tr;
  tr << 0.7193, -0.2848, -0.6336, 0, -0.9121, 0.4100, -0.6947, -0.2949, -0.6561;
  ARCID_EXPECT_NEAR(robot_chain(geometry(StjReading::elevation)).last_T_tool.linear(), tr,
                    kPrinted4);
}

// Both forms compose a handful of rotations of O(1) entries and translations of O(0.5 m): a few
// ulp of 0.5 m (the derivation of docs/kinematics.md §2.3 measured 7e-16). dh_from_lines takes x₁
// from the difference of the two feet of the UAJ-STJ common normal, whose rounding is ε·(0.1 m)
// against its length a₁, so the agreement degrades as 0.1 m / a₁ where the axes nearly intersect
// (in the L reading they do at D2 ≈ 1.016·D1, inside the D box).
double dh_tolerance(const DhChain& chain) {
  constexpr double kTolerance = 4e-15;
  return kTolerance * (1.0 + 0.1 / chain.links[0].parameters.a);
}

TEST(RobotChain, DhFormEqualsRotationsAboutLines) {
  boost::random::mt19937_64 engine(20261213);
  boost::random::uniform_real_distribution<double> dp(-40 * kRadiansPerDegree,
                                                      30 * kRadiansPerDegree);
  boost::random::uniform_real_distribution<double> ie(-20 * kRadiansPerDegree,
                                                      20 * kRadiansPerDegree);
  boost::random::uniform_real_distribution<double> d1(0.035, 0.056), d2(0.054, 0.093);
  for (StjReading r : {StjReading::literal, StjReading::elevation, StjReading::projections}) {
    for (int trial = 0; trial < 2000; ++trial) {
      const RobotGeometry g = geometry(r, d1(engine), d2(engine));
      const DhChain chain = robot_chain(g);
      const Eigen::Vector2d q(dp(engine), ie(engine));
      const Eigen::Matrix4d diff =
          forward_kinematics(chain, q).matrix() - base_T_platform(g, q).matrix();
      ASSERT_LT(diff.cwiseAbs().maxCoeff(), dh_tolerance(chain))
          << to_string(r) << " trial " << trial << " a1 = " << chain.links[0].parameters.a;
    }
  }
}

TEST(RobotChain, IntersectingUajAndStjInTheLiteralReading) {
  // The axes meet where the heel offset w = (−D1, 0, −D2) is normal to z₀ × z₁.
  const RobotGeometry mean = seed_robot_geometry();
  const Eigen::Vector3d n = uaj_axis(mean).direction.cross(stj_axis_neutral(mean).direction);
  const double d1 = 0.0556, d2 = -d1 * n.x() / n.z();
  ASSERT_TRUE(mean.d2_range.contains(d2));
  const RobotGeometry g = with_settings(mean, d1, d2);
  const DhChain chain = robot_chain(g);
  EXPECT_LT(chain.links[0].parameters.a, 1e-15);
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(0.3, -0.2), Eigen::Vector2d(-0.6, 0.3)}) {
    const Eigen::Matrix4d diff =
        forward_kinematics(chain, q).matrix() - base_T_platform(g, q).matrix();
    EXPECT_LT(diff.cwiseAbs().maxCoeff(), 4e-15);
  }
}

TEST(RobotChain, NeutralPoseAndSigns) {
  const RobotGeometry g = seed_robot_geometry();
  const Transform3 T = base_T_platform(g, Eigen::Vector2d::Zero());
  ARCID_EXPECT_NEAR(T.linear(), Eigen::Matrix3d::Identity(), 1e-15);
  ARCID_EXPECT_NEAR(T.translation(), Eigen::Vector3d(0, 0, 0.5 - 0.0729), 1e-16);
  // Dorsiflexion lifts the toes; eversion (right foot) lifts the lateral (−y) border.
  const Eigen::Vector3d toe(0.2, 0, 0), lateral(0, -0.1, 0), medial(0, 0.1, 0);
  EXPECT_GT((base_T_platform(g, {0.2, 0}) * toe).z(), (T * toe).z());
  const Transform3 ev = base_T_platform(g, {0, 0.2});
  EXPECT_GT((ev * lateral).z() - (ev * medial).z(), 0.0);
}

TEST(RobotInverseKinematics, LegLengthsAtNeutralByHand) {
  for (double d2 : {0.054, 0.0729, 0.093}) {
    const RobotGeometry g = with_settings(seed_robot_geometry(), 0.0483, d2);
    // A_i = (0.15, ∓0.06, 0.5 − D2), B_i = (0.10, ∓0.15, 0).
    const double expected = std::sqrt(0.05 * 0.05 + 0.09 * 0.09 + (0.5 - d2) * (0.5 - d2));
    ARCID_EXPECT_NEAR(leg_lengths(g, Eigen::Vector2d::Zero()), Eigen::Vector2d::Constant(expected),
                      1e-15);
  }
}

TEST(RobotForwardProblem, RoundTripOverTheWorkspace) {
  // Newton converges quadratically to 1e-12 m; the angle error is that over σ_min(J_q)
  // (≥ 1e-3 m away from the singular curve): ≤ 1e-9 rad.
  constexpr double kAngleTolerance = 1e-8;
  for (StjReading r : {StjReading::literal, StjReading::elevation}) {
    const RobotGeometry g = geometry(r);
    int unique = 0, multiple = 0;
    for (int dp = -40; dp <= 30; dp += 5) {
      for (int ie = -20; ie <= 20; ie += 5) {
        const Eigen::Vector2d q(dp * kRadiansPerDegree, ie * kRadiansPerDegree);
        const ConstrainedBounds cb = constrained_bounds(robot_state(g, q));
        if (cb.sigma_min < 1e-3) continue;  // on the singular curve the angles are not unique
        ForwardOptions options;
        options.initial_guess =
            q + Eigen::Vector2d(0.5 * kRadiansPerDegree, -0.5 * kRadiansPerDegree);
        const ForwardSolution s = solve_forward(g, leg_lengths(g, q), options);
        ASSERT_TRUE(s.status == RobotStatus::ok || s.status == RobotStatus::multiple_solutions)
            << to_string(s.status) << " at " << dp << ", " << ie;
        ARCID_EXPECT_NEAR(s.q, q, kAngleTolerance);
        EXPECT_LE(s.residual, options.length_tolerance);
        (s.status == RobotStatus::ok ? unique : multiple) += 1;
      }
    }
    // The map folds along the singular curve inside the workspace, so both cases occur.
    EXPECT_GT(unique, 0);
    EXPECT_GT(multiple, 0);
  }
}

TEST(RobotForwardProblem, EverySolutionReachesTheLengths) {
  // Across the fold (det J_q = 0 near θ_dp ≈ 9° at θ_ie = 0, L reading) two poses share their
  // leg lengths: each reported solution must reproduce them and be a distinct pose.
  const RobotGeometry g = seed_robot_geometry();
  const Eigen::Vector2d q(20 * kRadiansPerDegree, 10 * kRadiansPerDegree);
  const Eigen::Vector2d lengths = leg_lengths(g, q);
  ForwardOptions options;
  options.initial_guess = q;
  const ForwardSolution s = solve_forward(g, lengths, options);
  ASSERT_EQ(s.status, RobotStatus::multiple_solutions);
  ASSERT_GE(s.solutions.size(), 2u);
  ARCID_EXPECT_NEAR(s.q, q, 1e-9);  // the solution reached from the initial guess
  for (std::size_t i = 0; i < s.solutions.size(); ++i) {
    EXPECT_LT((leg_lengths(g, s.solutions[i]) - lengths).norm(), options.length_tolerance);
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GT((s.solutions[i] - s.solutions[j]).norm(), options.same_solution_tolerance);
    }
  }
}

TEST(RobotForwardProblem, OnTheSingularCurveTheStatusSaysSo) {
  // Bisect det J_q = 0 along θ_dp at θ_ie = 0 and solve for the lengths there: the two branches
  // merge, so the solution is not locally unique.
  const RobotGeometry g = seed_robot_geometry();
  const auto det = [&](double dp) {
    return robot_state(g, Eigen::Vector2d(dp, 0)).constrained_jacobian.determinant();
  };
  double lo = 0.0, hi = 30 * kRadiansPerDegree;
  ASSERT_LT(det(lo) * det(hi), 0.0);
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (det(lo) * det(mid) <= 0.0 ? hi : lo) = mid;
  }
  ForwardOptions options;
  options.initial_guess = Eigen::Vector2d(lo, 0);
  const ForwardSolution s = solve_forward(g, leg_lengths(g, options.initial_guess), options);
  EXPECT_EQ(s.status, RobotStatus::singular) << s.solutions.size() << " solutions";
  EXPECT_EQ(s.solutions.size(), 1u);
}

TEST(RobotForwardProblem, StatusesForBadInput) {
  const RobotGeometry g = seed_robot_geometry();
  EXPECT_EQ(solve_forward(g, Eigen::Vector2d(kNaN, 0.4)).status, RobotStatus::non_finite_input);
  const ForwardSolution far = solve_forward(g, Eigen::Vector2d(0.1, 0.9));
  EXPECT_EQ(far.status, RobotStatus::no_solution);
  EXPECT_FALSE(far.q.allFinite());
}

}  // namespace
}  // namespace arcid
