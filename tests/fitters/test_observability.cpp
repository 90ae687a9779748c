// Observability analysis: indices on known matrices, null spaces, the analytic Jacobians against
// finite differences, full rank of the circle steps, and pose-subset ranking by O4.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "arcid/core/residuals.hpp"
#include "arcid/fitters/observability.hpp"
#include "arcs3.hpp"
#include "eigen_assert.hpp"

namespace arcid {
namespace {

using std::numbers::pi;

TEST(AnalyzeJacobian, IndicesOfAKnownSpectrum) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(4, 3);
  J.diagonal() << 4.0, 2.0, 1.0;
  const Observability o = analyze_jacobian(J, {.column_scaling = false});
  ARCID_EXPECT_NEAR(o.singular_values, Eigen::Vector3d(4, 2, 1), 1e-15);
  EXPECT_EQ(o.rank, 3);
  EXPECT_EQ(o.null_space.cols(), 0);
  EXPECT_DOUBLE_EQ(o.condition_number, 4.0);
  EXPECT_NEAR(o.o1, 2.0 / std::sqrt(4.0), 1e-15);  // (4·2·1)^(1/3)/√m
  EXPECT_DOUBLE_EQ(o.o2, 0.25);
  EXPECT_DOUBLE_EQ(o.o3, 1.0);
  EXPECT_DOUBLE_EQ(o.o4, 0.25);
  EXPECT_NEAR(o.o5, 1.0 / 1.75, 1e-15);
  // Column scaling makes every column a unit vector: all singular values 1.
  const Observability scaled = analyze_jacobian(J);
  ARCID_EXPECT_NEAR(scaled.singular_values, Eigen::Vector3d::Ones(), 1e-15);
  ARCID_EXPECT_NEAR(scaled.column_scales, Eigen::Vector3d(0.25, 0.5, 1.0), 1e-15);
}

TEST(AnalyzeJacobian, NullSpaceNamesTheDependentParameters) {
  // Columns 0 and 2 are equal: x₀ − x₂ is not identifiable; column 1 is independent.
  Eigen::MatrixXd J(5, 3);
  J << 1, 0, 1,  //
      2, 1, 2,   //
      0, 3, 0,   //
      1, 1, 1,   //
      4, 0, 4;
  for (const bool scaling : {true, false}) {
    const Observability o = analyze_jacobian(J, {.column_scaling = scaling});
    EXPECT_EQ(o.rank, 2);
    ASSERT_EQ(o.null_space.cols(), 1);
    EXPECT_NEAR(std::abs(o.null_space.col(0).dot(Eigen::Vector3d(1, 0, -1).normalized())), 1.0,
                1e-12);
    EXPECT_TRUE(std::isfinite(o.o4));  // indices use σ_p, the smallest non-zero one
  }
}

TEST(AnalyzeJacobian, EmptyOrNonFiniteGivesRankZero) {
  EXPECT_EQ(analyze_jacobian(Eigen::MatrixXd(0, 3)).rank, 0);
  Eigen::MatrixXd J = Eigen::MatrixXd::Identity(3, 3);
  J(1, 1) = std::numeric_limits<double>::quiet_NaN();
  const Observability o = analyze_jacobian(J);
  EXPECT_EQ(o.rank, 0);
  EXPECT_TRUE(std::isnan(o.o4));
}

// Residuals (h_i, ρ_i − R) of circle3_jacobian's model at parameters x about `c`.
Eigen::VectorXd circle3_residuals(const Eigen::Matrix3Xd& p, const Circle3& c,
                                  const Eigen::Matrix<double, 6, 1>& x) {
  const Eigen::Matrix<double, 3, 2> e = plane_basis(c.normal);
  const Eigen::Vector3d n = (c.normal + e * x.segment<2>(3)).normalized();
  Eigen::VectorXd r(2 * p.cols());
  for (Eigen::Index i = 0; i < p.cols(); ++i) {
    const Eigen::Vector3d w = p.col(i) - x.head<3>();
    const double h = n.dot(w);
    r[2 * i] = h;
    r[2 * i + 1] = (w - h * n).norm() - x[5];
  }
  return r;
}

TEST(Jacobians, AnalyticMatchesFiniteDifferences) {
  const Circle3 c{{1, 2, -1}, Eigen::Vector3d(0.3, 0.4, -0.8).normalized(), 3.0};
  Eigen::Matrix3Xd p = test::arc3_points(c, 0.2, 2.0, 7);
  p.row(0).array() += 0.05;  // off the circle, so that h ≠ 0 and every term is exercised
  Circle3 at = c;
  at.center += Eigen::Vector3d(0.02, -0.01, 0.03);
  const Eigen::MatrixXd J = circle3_jacobian(p, at);
  Eigen::Matrix<double, 6, 1> x0;
  x0 << at.center, 0, 0, at.radius;
  // Central differences with h = 1e-6: truncation ~h² ≈ 1e-12, rounding ~ε/h ≈ 1e-10.
  const double h = 1e-6;
  for (int k = 0; k < 6; ++k) {
    Eigen::Matrix<double, 6, 1> plus = x0, minus = x0;
    plus[k] += h;
    minus[k] -= h;
    const Eigen::VectorXd fd =
        (circle3_residuals(p, at, plus) - circle3_residuals(p, at, minus)) / (2 * h);
    ARCID_EXPECT_NEAR(J.col(k), fd, 1e-8);
  }
  // The plane Jacobian of eq. 10 likewise.
  const Eigen::Vector4d abcd(0.3, -0.2, 0.9, -1.5);
  const Eigen::MatrixXd Jp = plane_jacobian(p, abcd);
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector4d plus = abcd, minus = abcd;
    plus[k] += h;
    minus[k] -= h;
    auto d = [&](const Eigen::Vector4d& q) {
      return Eigen::VectorXd(((q.head<3>().transpose() * p).array() + q[3]).matrix().transpose() /
                             q.head<3>().norm());
    };
    ARCID_EXPECT_NEAR(Jp.col(k), (d(plus) - d(minus)) / (2 * h), 1e-8);
  }
}

TEST(Jacobians, CircleStepsAreFullRankOnAnArc) {
  // The seed: "the identification Jacobian in Step 2 has full rank" (constrained centre), and the
  // 6-parameter circle in space likewise, even on a 10° arc.
  const Circle3 c{{5, -3, 2}, Eigen::Vector3d(1, 1, 1).normalized(), 40.0};
  for (const double span : {pi, 10 * pi / 180}) {
    const Eigen::Matrix3Xd p = test::arc3_points(c, 0.0, span, 15);
    EXPECT_EQ(analyze_jacobian(constrained_center_jacobian(p, c)).rank, 3);
    EXPECT_EQ(analyze_jacobian(circle3_jacobian(p, c)).rank, 6);
  }
}

TEST(PoseSelection, EvenlySpreadPosesRankAboveClusteredOnes) {
  // The seed: "the position set with many equally distributed points along the arc gave the
  // maximum O value". 60 candidate poses on a 120° arc; subsets of 10.
  const Circle3 c{{0, 0, 0}, Eigen::Vector3d(0, 0, 1), 50.0};
  const Eigen::Matrix3Xd p = test::arc3_points(c, 0.0, 2 * pi / 3, 60);
  std::vector<int> spread, clustered, half;
  for (int i = 0; i < 10; ++i) {
    spread.push_back(i * 59 / 9);
    clustered.push_back(i);
    half.push_back(2 * i);
  }
  const std::vector<std::vector<int>> subsets{clustered, {0, 1, 99}, spread, half};
  for (const bool circle_step : {false, true}) {
    SCOPED_TRACE(circle_step ? "circle3 Jacobian" : "plane Jacobian");
    const Eigen::MatrixXd J =
        circle_step ? circle3_jacobian(p, c) : plane_jacobian(p, Plane3{c.normal, 0.0});
    const auto ranked = rank_pose_subsets(J, circle_step ? 2 : 1, subsets);
    ASSERT_EQ(ranked.size(), 4u);
    EXPECT_EQ(ranked[0].candidate, 2u);  // spread
    EXPECT_EQ(ranked[1].candidate, 3u);  // half the arc
    EXPECT_EQ(ranked[2].candidate, 0u);  // clustered at one end
    EXPECT_EQ(ranked[3].candidate, 1u);  // invalid index: last, NaN
    EXPECT_TRUE(std::isnan(ranked[3].noise_amplification_index));
    EXPECT_GT(ranked[0].noise_amplification_index, ranked[1].noise_amplification_index);
  }
}

TEST(AnalyzeJacobian, EachIndexOfKnownSingularValues) {
  // Unscaled, a 4×3 Jacobian with orthogonal columns of norms 4, 2, 0.5 has exactly those
  // singular values: O1 = (4·2·0.5)^(1/3)/√4 = ∛4/2, O2 = σ₃/σ₁ = 1/8, O3 = σ₃ = 0.5,
  // O4 = σ₃²/σ₁ = 1/16, O5 = 1/Σ(1/σ) = 1/2.75, condition number 8. Distinct values, so an index
  // computed by another's formula shows.
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(4, 3);
  j(0, 0) = 4.0;
  j(1, 1) = 2.0;
  j(3, 2) = 0.5;
  const Observability o = analyze_jacobian(j, {.column_scaling = false});
  EXPECT_EQ(o.rank, 3);
  EXPECT_NEAR(o.o1, std::cbrt(4.0) / 2.0, 1e-15);
  EXPECT_NEAR(o.o2, 0.125, 1e-15);
  EXPECT_NEAR(o.o3, 0.5, 1e-15);
  EXPECT_NEAR(o.o4, 0.0625, 1e-15);
  EXPECT_NEAR(o.o5, 1.0 / 2.75, 1e-15);
  EXPECT_NEAR(o.condition_number, 8.0, 1e-14);
}

}  // namespace
}  // namespace arcid
