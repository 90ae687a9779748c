// Plane fits: every registered plane method on exact and noisy data, the identification
// Jacobian's gauge (exactly one vanishing singular value), column scaling, bad input.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <boost/random/mersenne_twister.hpp>
#include <boost/random/uniform_real_distribution.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "arcid/core/lines.hpp"
#include "arcid/fitters/observability.hpp"
#include "arcid/fitters/plane/lm.hpp"
#include "arcid/fitters/plane/svd.hpp"
#include "arcid/fitters/plane/tsvd_gn.hpp"
#include "arcid/fitters/registry.hpp"
#include "arcs.hpp"
#include "arcs3.hpp"
#include "eigen_assert.hpp"

namespace arcid {

void PrintTo(const PlaneMethod& m, std::ostream* os);

namespace {

// Exact coplanar points (coordinates ≤ ~100): all three methods find the plane to rounding;
// 1e-12 rad / 1e-10 absolute offset are ~100× the rounding of a centred 3×n SVD.
constexpr double kExactAngle = 1e-12;
constexpr double kExactOffset = 1e-10;
// Noisy data: svd, lm and tsvd-gn minimise the same Σd_i², so they agree to the iterative
// methods' stopping accuracy (relative step 1e-12), with room for the minimum's flatness.
constexpr double kAgreement = 1e-11;

// n random points in the plane through `point` with normal `normal` (spread ~`extent`).
Eigen::Matrix3Xd plane_cloud(const Eigen::Vector3d& point, const Eigen::Vector3d& normal,
                             double extent, int n, boost::random::mt19937_64& engine) {
  const Eigen::Matrix<double, 3, 2> basis = plane_basis(normal.normalized());
  boost::random::uniform_real_distribution<double> u(-extent, extent);
  Eigen::Matrix3Xd p(3, n);
  for (int i = 0; i < n; ++i) p.col(i) = point + basis * Eigen::Vector2d(u(engine), u(engine));
  return p;
}

class PlaneMethods : public ::testing::TestWithParam<PlaneMethod> {};

std::string method_name(const ::testing::TestParamInfo<PlaneMethod>& info) {
  std::string name(info.param.name);
  for (auto& c : name) {
    if (c == '-') c = '_';
  }
  return name;
}

void expect_plane(const PlaneFit& fit, const Eigen::Vector3d& normal, double offset,
                  double angle_tol, double offset_tol) {
  ASSERT_EQ(fit.summary.status, FitStatus::ok) << fit.summary.message;
  const Plane3 truth = canonical_plane(normal, offset);
  // atan2, not acos: acos(1 − ε) is already √(2ε) ≈ 1.5e-8, far above the tolerance.
  const Eigen::Vector3d& n = fit.plane.normal;
  EXPECT_LE(std::atan2(n.cross(truth.normal).norm(), n.dot(truth.normal)), angle_tol);
  EXPECT_NEAR(fit.plane.offset, truth.offset, offset_tol);
  EXPECT_NEAR(fit.plane.normal.norm(), 1.0, 1e-15);
}

TEST_P(PlaneMethods, ExactRandomPlanes) {
  const std::uint64_t seed = test::seed_for("ExactRandomPlanes");
  boost::random::mt19937_64 engine(seed);
  for (int trial = 0; trial < 20; ++trial) {
    const Circle3 c = test::random_circle3(engine);  // a random point and direction
    const Eigen::Matrix3Xd p = plane_cloud(c.center, c.normal, c.radius, 12, engine);
    SCOPED_TRACE("seed " + std::to_string(seed) + " trial " + std::to_string(trial));
    expect_plane(GetParam().fit(p), c.normal, c.normal.dot(c.center), kExactAngle,
                 kExactOffset * (1.0 + c.center.norm()));
  }
}

TEST_P(PlaneMethods, AgreesWithSvdOnNoisyData) {
  const std::uint64_t seed = test::seed_for("AgreesWithSvdOnNoisyData");
  boost::random::mt19937_64 engine(seed);
  const Eigen::Vector3d normal = Eigen::Vector3d(0.2, -0.5, 0.8).normalized();
  const Eigen::Matrix3Xd p =
      test::add_noise(plane_cloud(Eigen::Vector3d(5, 6, 7), normal, 3.0, 30, engine), 0.05, seed);
  const PlaneFit reference = find_plane_method("svd")->fit(p);
  const PlaneFit fit = GetParam().fit(p);
  ASSERT_EQ(fit.summary.status, FitStatus::ok) << fit.summary.message;
  ARCID_EXPECT_NEAR(fit.plane.normal, reference.plane.normal, kAgreement);
  EXPECT_NEAR(fit.plane.offset, reference.plane.offset, kAgreement * 10.0);
}

TEST_P(PlaneMethods, BadInput) {
  Eigen::Matrix3Xd two(3, 2);
  two << 0, 1, 0, 0, 0, 1;
  EXPECT_EQ(GetParam().fit(two).summary.status, FitStatus::too_few_points);
  Eigen::Matrix3Xd nan = Eigen::Matrix3Xd::Random(3, 5);
  nan(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(GetParam().fit(nan).summary.status, FitStatus::non_finite_input);
  EXPECT_EQ(GetParam().fit(Eigen::Matrix3Xd::Constant(3, 5, 2.0)).summary.status,
            FitStatus::degenerate_input);
  Eigen::Matrix3Xd line(3, 5);
  for (int i = 0; i < 5; ++i) line.col(i) = Eigen::Vector3d(1, 1, 1) * (i * 0.7 - 3.0);
  const PlaneFit collinear = GetParam().fit(line);
  EXPECT_EQ(collinear.summary.status, FitStatus::degenerate_input);
  EXPECT_FALSE(collinear.summary.output_written);
  EXPECT_TRUE(std::isnan(collinear.plane.offset));
}

INSTANTIATE_TEST_SUITE_P(Registry, PlaneMethods, ::testing::ValuesIn(plane_methods()), method_name);

Eigen::Matrix3Xd noisy_arc(std::uint64_t seed) {
  const Circle3 c{{10.0, -20.0, 30.0}, Eigen::Vector3d(1, -2, 0.5).normalized(), 8.0};
  return test::add_noise(test::arc3_points(c, 0.3, 1.2, 30), 0.05, seed);
}

TEST(PlaneIdentification, TruncatedSvdDropsExactlyTheGaugeDirection) {
  const Eigen::Matrix3Xd p = noisy_arc(test::seed_for("gauge"));
  const PlaneFit fit = fit_plane_tsvd_gn(p);
  ASSERT_EQ(fit.summary.status, FitStatus::ok) << fit.summary.message;
  EXPECT_EQ(fit.jacobian_rank, 3);
  for (const bool scaling : {true, false}) {
    const Observability o =
        analyze_jacobian(plane_jacobian(p, fit.plane), {.column_scaling = scaling});
    SCOPED_TRACE(scaling ? "column-scaled" : "unscaled");
    EXPECT_EQ(o.rank, 3);
    ASSERT_EQ(o.null_space.cols(), 1);
    // The vanishing direction is (A,B,C,D) itself: the scale gauge (docs/methods.md §7.2).
    Eigen::Vector4d abcd;
    abcd << fit.plane.normal, -fit.plane.offset;
    EXPECT_NEAR(std::abs(o.null_space.col(0).dot(abcd.normalized())), 1.0, 1e-10);
    EXPECT_LT(o.singular_values[3], 1e-12 * o.singular_values[0]);
    EXPECT_GT(o.singular_values[2], 1e-6 * o.singular_values[0]);
  }
}

TEST(PlaneIdentification, ColumnScalingDoesNotChangeTheSolution) {
  const Eigen::Matrix3Xd p = noisy_arc(test::seed_for("scaling"));
  const PlaneFit lm_scaled = fit_plane_lm(p, {.column_scaling = true});
  const PlaneFit lm_unscaled = fit_plane_lm(p, {.column_scaling = false});
  const PlaneFit gn_scaled = fit_plane_tsvd_gn(p, {.column_scaling = true});
  const PlaneFit gn_unscaled = fit_plane_tsvd_gn(p, {.column_scaling = false});
  for (const PlaneFit* f : {&lm_scaled, &lm_unscaled, &gn_scaled, &gn_unscaled}) {
    ASSERT_EQ(f->summary.status, FitStatus::ok) << f->summary.message;
  }
  ARCID_EXPECT_NEAR(lm_scaled.plane.normal, lm_unscaled.plane.normal, kAgreement);
  EXPECT_NEAR(lm_scaled.plane.offset, lm_unscaled.plane.offset, kAgreement * 10.0);
  ARCID_EXPECT_NEAR(gn_scaled.plane.normal, gn_unscaled.plane.normal, kAgreement);
  EXPECT_NEAR(gn_scaled.plane.offset, gn_unscaled.plane.offset, kAgreement * 10.0);
  // Eq. 8 makes every column of J·H a unit vector.
  const Eigen::MatrixXd J = plane_jacobian(p, lm_scaled.plane);
  const Eigen::MatrixXd scaled = J * column_scales(J).asDiagonal();
  ARCID_EXPECT_NEAR(scaled.colwise().norm(), Eigen::RowVector4d::Ones(), 1e-14);
}

TEST(PlaneIdentification, ClosedFormFitsBuildNoJacobian) {
  EXPECT_EQ(find_plane_method("svd")->fit(noisy_arc(1)).jacobian_rank, 0);
  EXPECT_EQ(find_plane_method("lm")->fit(noisy_arc(1)).jacobian_rank, 3);
}

// The svd plane's fast route (eigenvectors of the 3×3 scatter, one pass) against the accurate
// one (SVD of the centred 3×n data, computed here in full): on well-posed arcs in space the fast
// route runs and the normals agree to 1e-12 rad (the route's own error bound) and the offsets to
// 1e-12 of the spread; on clouds whose normal is ill-determined the SVD runs.
constexpr double kRouteAgreement = 1e-12;

Eigen::Vector3d svd_normal(const Eigen::Matrix3Xd& p) {
  const Eigen::Vector3d m = p.rowwise().mean();
  const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(p.colwise() - m, Eigen::ComputeFullU);
  return svd.matrixU().col(2);
}

TEST(PlaneSvdRoutes, ScatterRouteAgreesWithTheSvdOfTheData) {
  const std::uint64_t seed = test::seed_for("ScatterRoute");
  boost::random::mt19937_64 engine(seed);
  boost::random::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    const Circle3 c = test::random_circle3(engine);
    const double span = (60.0 + 300.0 * unit(engine)) * std::numbers::pi / 180.0;
    const double sigma = c.radius * std::pow(10.0, -4.0 + 2.8 * unit(engine));  // ≤ 0.063 R
    const int n = static_cast<int>(std::pow(10.0, 1.0 + 3.0 * unit(engine)));   // 10 to 10⁴
    const Eigen::Matrix3Xd p =
        test::add_noise(test::arc3_points(c, unit(engine), span, n), sigma, seed + trial);
    SCOPED_TRACE("seed " + std::to_string(seed) + " trial " + std::to_string(trial));
    const PlaneFit fit = fit_plane_svd(p);
    ASSERT_EQ(fit.summary.status, FitStatus::ok);
    EXPECT_EQ(fit.summary.message, "closed form (eigenvectors of the centred scatter)");
    const Eigen::Vector3d reference = svd_normal(p);
    EXPECT_LE(angle_between_lines(fit.plane.normal, reference), kRouteAgreement);
    const double spread = (p.colwise() - p.rowwise().mean()).norm() / std::sqrt(n);
    const double offset = std::abs(reference.dot(p.rowwise().mean()));
    EXPECT_NEAR(fit.plane.offset, offset, kRouteAgreement * (spread + offset));
  }
}

TEST(PlaneSvdRoutes, IllDeterminedNormalsTakeTheSvd) {
  boost::random::mt19937_64 engine(test::seed_for("ScatterRouteHard"));
  boost::random::uniform_real_distribution<double> u(-1.0, 1.0);
  // A nearly collinear cloud (width 1e-6 of its length), and a rod of round cross-section
  // (width 0.1, 16 points per ring: the two smallest eigenvalues equal, no normal at all).
  Eigen::Matrix3Xd thin(3, 50), rod(3, 64);
  for (int i = 0; i < 50; ++i) {
    thin.col(i) = Eigen::Vector3d(u(engine), 1e-6 * u(engine), 1e-6 * u(engine));
  }
  for (int i = 0; i < 64; ++i) {
    const double t = 2.0 * std::numbers::pi * (i % 16) / 16.0;
    rod.col(i) = Eigen::Vector3d(i / 16 - 1.5, 0.1 * std::cos(t), 0.1 * std::sin(t));
  }
  const PlaneFit thin_fit = fit_plane_svd(thin);
  ASSERT_EQ(thin_fit.summary.status, FitStatus::ok) << thin_fit.summary.message;
  EXPECT_EQ(thin_fit.summary.message, "closed form (SVD of the centred data)");
  EXPECT_LE(angle_between_lines(thin_fit.plane.normal, svd_normal(thin)), kRouteAgreement);
  const PlaneFit rod_fit = fit_plane_svd(rod);
  ASSERT_EQ(rod_fit.summary.status, FitStatus::ok) << rod_fit.summary.message;
  EXPECT_EQ(rod_fit.summary.message, "closed form (SVD of the centred data)");
}

}  // namespace
}  // namespace arcid
