// The 3D suite, written once and run over every plane method × every 3D circle method of the
// registry (projected:<m> for every registered 2D fitter m): a method added to the registry is
// tested here with no further code.
#include <gtest/gtest.h>

#include <boost/random/mersenne_twister.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <tuple>

#include "arcid/core/lines.hpp"
#include "arcid/fitters/registry.hpp"
#include "arcs.hpp"
#include "arcs3.hpp"
#include "eigen_assert.hpp"

namespace arcid {

void PrintTo(const PlaneMethod& m, std::ostream* os) { *os << m.name; }
void PrintTo(const Circle3Method& m, std::ostream* os) { *os << m.name; }

namespace {

using std::numbers::pi;
using Combination = std::tuple<PlaneMethod, Circle3Method>;

// Exact arcs of random circles (centre up to 100, radius down to 0.1): the coordinates carry
// rounding ε·100 ≈ 2e-14, i.e. up to 2e-13 of the smallest radius. A 10° arc amplifies that by
// its conditioning, ~(2/α)² ≈ 130 for the centre and ~2/α ≈ 11 for the normal, so 1e-9 of R
// (centre, radius) and 1e-9 rad (normal) leave a factor ~30 of room; iterative fits stop at
// rounding level, far inside.
constexpr double kExactRelative = 1e-9;
constexpr double kExactAngle = 1e-9;

class Fit3dCombinations : public ::testing::TestWithParam<Combination> {
 protected:
  const PlaneMethod& plane() const { return std::get<0>(GetParam()); }
  const Circle3Method& circle() const { return std::get<1>(GetParam()); }
  Circle3Fit fit(const Eigen::Matrix3Xd& p) const { return circle().fit(p, plane().fit); }
};

std::string combination_name(const ::testing::TestParamInfo<Combination>& info) {
  std::string name =
      std::string(std::get<0>(info.param).name) + "__" + std::get<1>(info.param).name;
  for (auto& c : name) {
    if (c == '-' || c == ':') c = '_';
  }
  return name;
}

void expect_circle(const Circle3Fit& fit, const Circle3& truth, double rel_tol, double angle_tol) {
  ASSERT_EQ(fit.summary.status, FitStatus::ok) << fit.summary.message;
  ASSERT_TRUE(fit.summary.output_written);
  const double tol = rel_tol * truth.radius;
  ARCID_EXPECT_NEAR(fit.circle.center, truth.center, tol);
  EXPECT_NEAR(fit.circle.radius, truth.radius, tol);
  EXPECT_LE(angle_between_lines(fit.circle.normal, truth.normal), angle_tol);
  EXPECT_NEAR(fit.circle.normal.norm(), 1.0, 1e-14);
  // The plane is the circle's: same normal, through the centre.
  EXPECT_NEAR(std::abs(fit.plane.normal.dot(fit.circle.normal)), 1.0, 1e-14);
  EXPECT_NEAR(fit.plane.normal.dot(fit.circle.center), fit.plane.offset,
              1e-12 * (1.0 + fit.circle.center.norm()));
}

void expect_failure(const Circle3Fit& fit, FitStatus status) {
  EXPECT_EQ(fit.summary.status, status) << fit.summary.message;
  EXPECT_FALSE(fit.summary.output_written);
  EXPECT_TRUE(std::isnan(fit.circle.radius));
}

TEST_P(Fit3dCombinations, ExactArcsAboutRandomAxes) {
  const std::uint64_t seed = test::seed_for("ExactArcsAboutRandomAxes");
  boost::random::mt19937_64 engine(seed);
  for (const double span_deg : {342.0, 120.0, 60.0, 30.0, 10.0}) {
    for (int trial = 0; trial < 8; ++trial) {
      const Circle3 truth = test::random_circle3(engine);
      const Eigen::Matrix3Xd p = test::arc3_points(truth, 0.1 * trial, span_deg * pi / 180, 25);
      SCOPED_TRACE("seed " + std::to_string(seed) + ", span " + std::to_string(span_deg) +
                   "°, trial " + std::to_string(trial) + ", R " + std::to_string(truth.radius));
      expect_circle(fit(p), truth, kExactRelative, kExactAngle);
    }
  }
}

TEST_P(Fit3dCombinations, ExactThreePoints) {
  if (circle().min_points > 3) GTEST_SKIP() << "needs more than 3 points";
  const Circle3 truth{{1.0, -2.0, 3.0}, Eigen::Vector3d(1, 2, 2).normalized(), 4.0};
  expect_circle(fit(test::arc3_points(truth, 0.0, 4.0, 3)), truth, kExactRelative, kExactAngle);
}

TEST_P(Fit3dCombinations, LargeOffset) {
  // Centre at 1e5: coordinates are rounded to ε·1e5 ≈ 2e-11, so 1e3 ulps of the offset.
  const double offset = 1e5;
  const Circle3 truth{{offset, -offset, offset}, Eigen::Vector3d(0.3, -0.4, 0.5).normalized(), 2.0};
  const double tol = 1e3 * std::numeric_limits<double>::epsilon() * offset;
  expect_circle(fit(test::arc3_points(truth, 0.5, pi, 40)), truth, tol / truth.radius, tol);
}

TEST_P(Fit3dCombinations, TooFewPoints) {
  const Circle3 truth{{0, 0, 0}, {0, 0, 1}, 1.0};
  for (int n = 0; n < circle().min_points; ++n) {
    expect_failure(fit(test::arc3_points(truth, 0, 1, n)), FitStatus::too_few_points);
  }
}

TEST_P(Fit3dCombinations, NonFiniteInput) {
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Eigen::Matrix3Xd p = test::arc3_points(Circle3{{0, 0, 0}, {0, 1, 0}, 1.0}, 0, 3, 10);
    p(2, 4) = bad;
    expect_failure(fit(p), FitStatus::non_finite_input);
  }
}

TEST_P(Fit3dCombinations, CoincidentPoints) {
  expect_failure(fit(Eigen::Matrix3Xd::Constant(3, 8, 4.5)), FitStatus::degenerate_input);
}

TEST_P(Fit3dCombinations, CollinearPoints) {
  Eigen::Matrix3Xd p(3, 6);
  for (int i = 0; i < 6; ++i) p.col(i) = Eigen::Vector3d(1, 2, 3) + i * Eigen::Vector3d(1, -1, 2);
  expect_failure(fit(p), FitStatus::degenerate_input);
}

INSTANTIATE_TEST_SUITE_P(Registry, Fit3dCombinations,
                         ::testing::Combine(::testing::ValuesIn(plane_methods()),
                                            ::testing::ValuesIn(circle3_methods())),
                         combination_name);

TEST(Fit3dRegistry, EveryCircle2MethodHasAProjectedVariant) {
  for (const auto& m : circle2_methods()) {
    const Circle3Method* projected = find_circle3_method("projected:" + std::string(m.name));
    ASSERT_NE(projected, nullptr) << m.name;
    EXPECT_EQ(projected->circle2, &m);
  }
  EXPECT_NE(find_circle3_method("constrained"), nullptr);
  EXPECT_NE(find_circle3_method("geometric3d"), nullptr);
  EXPECT_EQ(find_circle3_method("projected:no-such-method"), nullptr);
  EXPECT_EQ(circle3_methods().size(), circle2_methods().size() + 2);
}

TEST(Fit3dRegistry, NamesAreUniqueAndLookupWorks) {
  const auto planes = plane_methods();
  for (std::size_t i = 0; i < planes.size(); ++i) {
    EXPECT_EQ(find_plane_method(planes[i].name), &planes[i]);
    for (std::size_t j = i + 1; j < planes.size(); ++j) EXPECT_NE(planes[i].name, planes[j].name);
  }
  const auto circles = circle3_methods();
  for (std::size_t i = 0; i < circles.size(); ++i) {
    EXPECT_EQ(find_circle3_method(circles[i].name), &circles[i]);
    for (std::size_t j = i + 1; j < circles.size(); ++j) {
      EXPECT_NE(circles[i].name, circles[j].name);
    }
  }
  EXPECT_EQ(find_plane_method("nope"), nullptr);
}

}  // namespace
}  // namespace arcid
