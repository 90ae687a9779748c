// The 2D fitter suite, written once and run over the whole registry: a method added to
// fitters/src/registry.cpp is tested here with no further code.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "arcid/fitters/registry.hpp"
#include "arcs.hpp"
#include "eigen_assert.hpp"

namespace arcid {

// gtest prints the parameter by name instead of as raw bytes.
void PrintTo(const Circle2Method& m, std::ostream* os) { *os << m.name; }

namespace {

using std::numbers::pi;

// Exact data: what every method achieves is rounding (ε = 2.2e-16 relative to R) amplified by the
// arc's conditioning, which grows as (2/α)² for a span α (KCR ∝ α⁻²): measured worst over the
// registry 4e-16 on the full circle, 1.7e-15 on 60°, 1.6e-12 on 5° (Kåsa's normal equations;
// the others 8e-14). 64 ε · max(1, (2/α)²) is 1.4e-14, 5e-14 and 7.5e-12: a margin of 5-35 over
// the measured worst, yet 1e3-1e5 times tighter than one 1e-9 for every span.
double exact_tolerance(double span) {
  return 64.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::pow(2.0 / span, 2));
}
// Equivariance: fit(T p) vs T(fit p) on noisy data. Both sides are rounded differently, and the
// geometric minimum is only located to its stopping tolerance, so relative 1e-7.
constexpr double kEquivariance = 1e-7;

class Circle2Methods : public ::testing::TestWithParam<Circle2Method> {};

std::string method_name(const ::testing::TestParamInfo<Circle2Method>& info) {
  std::string name(info.param.name);
  for (auto& c : name) {
    if (c == '-' || c == ':') c = '_';
  }
  return name;
}

void expect_circle(const Circle2Fit& fit, const Circle2& truth, double rel_tol) {
  ASSERT_EQ(fit.summary.status, FitStatus::ok) << fit.summary.message;
  ASSERT_TRUE(fit.summary.output_written);
  const double tol = rel_tol * truth.radius;
  ARCID_EXPECT_NEAR(fit.circle.center, truth.center, tol);
  EXPECT_NEAR(fit.circle.radius, truth.radius, tol);
}

void expect_failure(const Circle2Fit& fit, FitStatus status) {
  EXPECT_EQ(fit.summary.status, status) << fit.summary.message;
  EXPECT_FALSE(fit.summary.output_written);
  EXPECT_TRUE(std::isnan(fit.circle.radius));
}

TEST_P(Circle2Methods, ExactFullCircle) {
  const Circle2 truth{{3.0, -2.0}, 5.0};
  const double span = 2 * pi * 19 / 20;
  expect_circle(GetParam().fit(test::arc_points(truth, 0.3, span, 20)), truth,
                exact_tolerance(span));
}

TEST_P(Circle2Methods, Exact60DegreeArc) {
  const Circle2 truth{{-1.5, 0.25}, 1.0};
  expect_circle(GetParam().fit(test::arc_points(truth, 1.0, pi / 3, 20)), truth,
                exact_tolerance(pi / 3));
}

TEST_P(Circle2Methods, Exact5DegreeArc) {
  const Circle2 truth{{10.0, 20.0}, 2.0};
  expect_circle(GetParam().fit(test::arc_points(truth, -0.4, 5 * pi / 180, 30)), truth,
                exact_tolerance(5 * pi / 180));
}

TEST_P(Circle2Methods, ExactThreePoints) {
  if (GetParam().min_points > 3) GTEST_SKIP() << "needs more than 3 points";
  const Circle2 truth{{0.5, 0.5}, 3.0};
  Eigen::Matrix2Xd p(2, 3);
  p.col(0) = truth.center + truth.radius * Eigen::Vector2d(1, 0);
  p.col(1) = truth.center + truth.radius * Eigen::Vector2d(std::cos(2.0), std::sin(2.0));
  p.col(2) = truth.center + truth.radius * Eigen::Vector2d(std::cos(4.0), std::sin(4.0));
  expect_circle(GetParam().fit(p), truth, exact_tolerance(2 * pi));  // spread over 4 rad
}

// --- equivariance -----------------------------------------------------------------------

Eigen::Matrix2Xd noisy_arc(std::uint64_t seed) {
  return test::add_noise(test::arc_points(Circle2{{0.3, -0.2}, 1.0}, 0.2, 2.0, 25), 0.03, seed);
}

void expect_same_circle(const Circle2Fit& a, const Circle2& b, double tol) {
  ASSERT_EQ(a.summary.status, FitStatus::ok) << a.summary.message;
  ARCID_EXPECT_NEAR(a.circle.center, b.center, tol);
  EXPECT_NEAR(a.circle.radius, b.radius, tol);
}

TEST_P(Circle2Methods, TranslationEquivariant) {
  if (!GetParam().invariance.translation) GTEST_SKIP() << "not translation invariant";
  const Eigen::Matrix2Xd p = noisy_arc(test::seed_for("translation"));
  const Circle2Fit base = GetParam().fit(p);
  ASSERT_EQ(base.summary.status, FitStatus::ok);
  const Eigen::Vector2d shift(123.0, -456.0);
  Circle2 expected = base.circle;
  expected.center += shift;
  expect_same_circle(GetParam().fit(p.colwise() + shift), expected, kEquivariance * shift.norm());
}

TEST_P(Circle2Methods, RotationEquivariant) {
  if (!GetParam().invariance.rotation) GTEST_SKIP() << "not rotation invariant";
  const Eigen::Matrix2Xd p = noisy_arc(test::seed_for("rotation"));
  const Circle2Fit base = GetParam().fit(p);
  ASSERT_EQ(base.summary.status, FitStatus::ok);
  const Eigen::Matrix2d rot = Eigen::Rotation2Dd(0.7).toRotationMatrix();
  const Circle2 expected{rot * base.circle.center, base.circle.radius};
  expect_same_circle(GetParam().fit(rot * p), expected, kEquivariance);
}

TEST_P(Circle2Methods, ScaleEquivariant) {
  if (!GetParam().invariance.scaling) GTEST_SKIP() << "not scale invariant";
  const Eigen::Matrix2Xd p = noisy_arc(test::seed_for("scaling"));
  const Circle2Fit base = GetParam().fit(p);
  ASSERT_EQ(base.summary.status, FitStatus::ok);
  const double s = 1e3;
  const Circle2 expected{s * base.circle.center, s * base.circle.radius};
  expect_same_circle(GetParam().fit(s * p), expected, kEquivariance * s);
}

// --- curated hard cases -------------------------------------------------------------------

TEST_P(Circle2Methods, LargeOffsets) {
  // The centre sits at 1e4 and 1e7. Each coordinate is rounded to eps·offset, so the tolerance is
  // relative to the offset: 1000 ulps of it (the half circle's conditioning is benign).
  for (const double offset : {1e4, 1e7}) {
    const Circle2 truth{{offset, -offset}, 1.0};
    const Circle2Fit fit = GetParam().fit(test::arc_points(truth, 0.0, pi, 40));
    SCOPED_TRACE("offset " + std::to_string(offset));
    expect_circle(fit, truth, 1e3 * std::numeric_limits<double>::epsilon() * offset);
  }
}

TEST_P(Circle2Methods, HugeRadius) {
  const Circle2 truth{{0.0, -1e6}, 1e6};
  expect_circle(GetParam().fit(test::arc_points(truth, pi / 2 - 0.01, 0.02, 30)), truth, 1e-6);
}

TEST_P(Circle2Methods, DuplicatePointsStillDefineTheCircle) {
  const Circle2 truth{{1.0, 1.0}, 2.0};
  Eigen::Matrix2Xd p = test::arc_points(truth, 0.0, 3.0, 10);
  Eigen::Matrix2Xd q(2, 20);
  q << p, p;
  expect_circle(GetParam().fit(q), truth, exact_tolerance(3.0));
}

TEST_P(Circle2Methods, PointAtTheCentreIsNoCrash) {
  Eigen::Matrix2Xd p = test::add_noise(test::arc_points(Circle2{{0, 0}, 1.0}, 0, 2 * pi, 12), 0.01,
                                       test::seed_for("centre"));
  p.col(0).setZero();
  const Circle2Fit fit = GetParam().fit(p);
  ASSERT_TRUE(fit.summary.output_written) << fit.summary.message;
  EXPECT_TRUE(fit.circle.center.allFinite());
  EXPECT_NEAR(fit.circle.radius, 1.0, 0.2);  // one outlier in 12 moves R by ~1/12
}

TEST_P(Circle2Methods, NearlyCollinearIsLineOrHugeCircle) {
  // Sagitta 1e-12 of the chord: either a (correct) huge circle or degenerate_input, never NaN.
  Eigen::Matrix2Xd p(2, 5);
  p << -1, -0.5, 0, 0.5, 1,  //
      0, 0.75e-12, 1e-12, 0.75e-12, 0;
  const Circle2Fit fit = GetParam().fit(p);
  if (fit.summary.output_written) {
    EXPECT_TRUE(fit.circle.center.allFinite());
    EXPECT_GT(fit.circle.radius, 1e10);
  } else {
    EXPECT_EQ(fit.summary.status, FitStatus::degenerate_input) << fit.summary.message;
  }
}

// --- bad input: every class gets its status ---------------------------------------------------

TEST_P(Circle2Methods, TooFewPoints) {
  for (int n = 0; n < GetParam().min_points; ++n) {
    expect_failure(GetParam().fit(test::arc_points(Circle2{{0, 0}, 1}, 0, 1, n)),
                   FitStatus::too_few_points);
  }
}

TEST_P(Circle2Methods, NonFiniteInput) {
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    Eigen::Matrix2Xd p = test::arc_points(Circle2{{0, 0}, 1}, 0, 3, 10);
    p(1, 4) = bad;
    expect_failure(GetParam().fit(p), FitStatus::non_finite_input);
  }
}

TEST_P(Circle2Methods, CoincidentPoints) {
  expect_failure(GetParam().fit(Eigen::Matrix2Xd::Constant(2, 8, 4.5)),
                 FitStatus::degenerate_input);
}

TEST_P(Circle2Methods, CollinearPoints) {
  Eigen::Matrix2Xd p(2, 6);
  p << 0, 1, 2, 3, 4, 5,  //
      1, 3, 5, 7, 9, 11;
  expect_failure(GetParam().fit(p), FitStatus::degenerate_input);
}

INSTANTIATE_TEST_SUITE_P(Registry, Circle2Methods, ::testing::ValuesIn(circle2_methods()),
                         method_name);

TEST(Circle2Registry, NamesAreUniqueAndLookupWorks) {
  const auto methods = circle2_methods();
  for (std::size_t i = 0; i < methods.size(); ++i) {
    EXPECT_EQ(find_circle2_method(methods[i].name), &methods[i]);
    for (std::size_t j = i + 1; j < methods.size(); ++j)
      EXPECT_NE(methods[i].name, methods[j].name);
  }
  EXPECT_EQ(find_circle2_method("no-such-method"), nullptr);
}

}  // namespace
}  // namespace arcid
