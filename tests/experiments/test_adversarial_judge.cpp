// The adversarial judge fed wrong fits: a wrong centre, a wrong radius, a wrong normal, a wrong
// status, a non-finite output labelled ok, each must fail; the true circle must pass. A judge that
// ignores one of these lets every method's wrong answer through the corpus.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "arcid/experiments/adversarial_corpus.hpp"

namespace arcid::exp {
namespace {

Circle2Fit fit2(const Circle2& circle, FitStatus status = FitStatus::ok) {
  Circle2Fit f;
  f.circle = circle;
  f.summary.status = status;
  f.summary.message = "hand-made";
  f.summary.output_written = status == FitStatus::ok || status == FitStatus::max_iterations;
  return f;
}

// A case that expects a correct circle with positive tolerances (the first such in the corpus).
const AdversarialCase2& correct_case() {
  static const std::vector<AdversarialCase2> corpus = circle2_corpus({.large_points = 100, .only = {}});
  for (const auto& c : corpus) {
    if (c.expect.outcome == Expected::correct && c.expect.center_tolerance > 0 &&
        c.expect.radius_tolerance > 0 && std::isfinite(c.truth.radius)) {
      return c;
    }
  }
  ADD_FAILURE() << "no case expects a correct circle";
  return corpus.front();
}

TEST(AdversarialJudge, TheTruthPassesAndEachWrongPartFails) {
  const AdversarialCase2& c = correct_case();
  const Expectation& e = c.expect;
  SCOPED_TRACE(c.name);
  const Verdict truth = judge(c, e, fit2(c.truth));
  EXPECT_TRUE(truth.pass) << truth.reason;
  EXPECT_TRUE(truth.correct);
  // Just inside each tolerance still passes: the judge measures, it does not demand exactness.
  Circle2 inside = c.truth;
  inside.center.x() += 0.5 * e.center_tolerance;
  inside.radius += 0.5 * e.radius_tolerance;
  EXPECT_TRUE(judge(c, e, fit2(inside)).pass);
  Circle2 wrong_center = c.truth;
  wrong_center.center.y() += 2.0 * e.center_tolerance;
  const Verdict vc = judge(c, e, fit2(wrong_center));
  EXPECT_FALSE(vc.pass);
  EXPECT_FALSE(vc.correct);
  EXPECT_NEAR(vc.center_error, 2.0 * e.center_tolerance, 1e-12 * (1 + c.scale));
  EXPECT_FALSE(vc.reason.empty());
  for (const double sign : {1.0, -1.0}) {
    Circle2 wrong_radius = c.truth;
    wrong_radius.radius += sign * 2.0 * e.radius_tolerance;
    const Verdict vr = judge(c, e, fit2(wrong_radius));
    EXPECT_FALSE(vr.pass) << "radius error " << sign * 2.0 * e.radius_tolerance;
    EXPECT_NEAR(vr.radius_error, sign * 2.0 * e.radius_tolerance, 1e-12 * (1 + c.scale));
  }
  // The right circle with a status that is not ok: `correct` requires ok.
  for (const FitStatus s : {FitStatus::max_iterations, FitStatus::numerical_failure,
                            FitStatus::degenerate_input, FitStatus::too_few_points}) {
    EXPECT_FALSE(judge(c, e, fit2(c.truth, s)).pass) << to_string(s);
  }
  // ok with a non-finite output.
  Circle2 nan_circle = c.truth;
  nan_circle.radius = kNaN;
  const Verdict vn = judge(c, e, fit2(nan_circle));
  EXPECT_FALSE(vn.pass);
  EXPECT_FALSE(vn.finite);
}

TEST(AdversarialJudge, StatusExpectationsRequireExactlyThatStatus) {
  const AdversarialCase2& c = correct_case();
  for (const Expected outcome :
       {Expected::too_few_points, Expected::non_finite_input, Expected::degenerate_input}) {
    Expectation e;
    e.outcome = outcome;
    EXPECT_FALSE(judge(c, e, fit2(c.truth)).pass) << to_string(outcome) << ": ok instead";
    EXPECT_FALSE(judge(c, e, fit2(Circle2{{kNaN, kNaN}, kNaN}, FitStatus::numerical_failure)).pass)
        << to_string(outcome) << ": numerical_failure instead";
  }
  Expectation few;
  few.outcome = Expected::too_few_points;
  EXPECT_TRUE(judge(c, few, fit2(Circle2{{kNaN, kNaN}, kNaN}, FitStatus::too_few_points)).pass);
  // correct_or_fail: a failure with no output passes, a wrong ok circle does not.
  Expectation either = c.expect;
  either.outcome = Expected::correct_or_fail;
  EXPECT_TRUE(
      judge(c, either, fit2(Circle2{{kNaN, kNaN}, kNaN}, FitStatus::numerical_failure)).pass);
  Circle2 wrong = c.truth;
  wrong.radius += 2.0 * either.radius_tolerance;
  EXPECT_FALSE(judge(c, either, fit2(wrong)).pass);
}

TEST(AdversarialJudge, ThreeDimensionalFitsWithAWrongPart) {
  const std::vector<AdversarialCase3> corpus = circle3_corpus({.large_points = 100, .only = {}});
  const AdversarialCase3* c = nullptr;
  for (const auto& k : corpus) {
    if (k.circle.outcome == Expected::correct && k.circle.center_tolerance > 0 &&
        k.circle.radius_tolerance > 0 && k.circle.normal_tolerance > 0 &&
        std::isfinite(k.truth.radius)) {
      c = &k;
      break;
    }
  }
  ASSERT_NE(c, nullptr);
  SCOPED_TRACE(c->name);
  const Expectation& e = c->circle;
  const auto fit3 = [&](const Circle3& circle) {
    Circle3Fit f;
    f.circle = circle;
    f.plane = c->plane_truth;
    f.summary.status = FitStatus::ok;
    f.summary.output_written = true;
    return f;
  };
  EXPECT_TRUE(judge(*c, e, fit3(c->truth)).pass) << judge(*c, e, fit3(c->truth)).reason;
  Circle3 wrong_center = c->truth;
  wrong_center.center += 2.0 * e.center_tolerance * c->truth.normal;
  EXPECT_FALSE(judge(*c, e, fit3(wrong_center)).pass);
  Circle3 wrong_radius = c->truth;
  wrong_radius.radius -= 2.0 * e.radius_tolerance;
  EXPECT_FALSE(judge(*c, e, fit3(wrong_radius)).pass);
  // A normal tilted by twice its tolerance about an in-plane direction.
  Circle3 wrong_normal = c->truth;
  const Eigen::Vector3d in_plane = c->truth.normal.unitOrthogonal();
  const double tilt = 2.0 * e.normal_tolerance;
  wrong_normal.normal = std::cos(tilt) * c->truth.normal + std::sin(tilt) * in_plane;
  const Verdict vn = judge(*c, e, fit3(wrong_normal));
  EXPECT_FALSE(vn.pass);
  EXPECT_NEAR(vn.normal_error, tilt, 1e-9);
}

}  // namespace
}  // namespace arcid::exp
