// Seeded Monte Carlo: geometric3d (the ML circle in space) is at least as accurate as every other
// registered 3D circle method in median axis error, and clearly better where theory says so.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/random/mersenne_twister.hpp>
#include <cmath>
#include <numbers>
#include <span>
#include <string>
#include <vector>

#include "arcid/core/lines.hpp"
#include "arcid/fitters/registry.hpp"
#include "arcs.hpp"
#include "arcs3.hpp"

namespace arcid {
namespace {

using std::numbers::pi;

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

struct AxisErrors {
  std::vector<double> direction;  // rad, modulo sign; NaN where the method did not succeed
  std::vector<double> position;   // distance of the fitted centre from the true axis line
};

// Errors of each method (svd plane: all plane methods give the same TLS plane to 1e-11) on the
// same seeded noisy arcs of random circles, R = 100, 25 points, σ = 1 (σ/R = 0.01).
std::vector<AxisErrors> run(std::span<const Circle3Method> methods, double span, int trials,
                            std::uint64_t seed) {
  const PlaneMethod& plane = *find_plane_method("svd");
  std::vector<AxisErrors> errors(methods.size());
  boost::random::mt19937_64 engine(seed);
  for (int t = 0; t < trials; ++t) {
    Circle3 truth = test::random_circle3(engine);
    truth.radius = 100.0;
    const Eigen::Matrix3Xd p =
        test::add_noise(test::arc3_points(truth, 0.0, span, 25), 1.0, seed + 1 + t);
    for (std::size_t m = 0; m < methods.size(); ++m) {
      const Circle3Fit fit = methods[m].fit(p, plane.fit);
      // geometric3d must always succeed; another method may fail a trial (e.g. an iterative 2D
      // fit at its iteration cap), which is then left out of the paired comparison.
      if (methods[m].name == "geometric3d") {
        EXPECT_EQ(fit.summary.status, FitStatus::ok)
            << "trial " << t << ": " << fit.summary.message;
      }
      if (!fit.summary.ok()) {
        errors[m].direction.push_back(kNaN);
        errors[m].position.push_back(kNaN);
        continue;
      }
      errors[m].direction.push_back(angle_between_lines(fit.circle.normal, truth.normal));
      const Eigen::Vector3d w = fit.circle.center - truth.center;
      errors[m].position.push_back((w - truth.normal * truth.normal.dot(w)).norm());
    }
  }
  return errors;
}

// Medians of a's and b's errors over the trials where both succeeded: a paired comparison, so a
// method that fails the hard trials is not credited with its easy ones only.
struct PairedMedians {
  double a_direction = kNaN, b_direction = kNaN, a_position = kNaN, b_position = kNaN;
  std::size_t trials = 0;
};

PairedMedians paired(const AxisErrors& a, const AxisErrors& b) {
  AxisErrors ca, cb;
  for (std::size_t t = 0; t < a.direction.size(); ++t) {
    if (std::isnan(a.direction[t]) || std::isnan(b.direction[t])) continue;
    ca.direction.push_back(a.direction[t]);
    ca.position.push_back(a.position[t]);
    cb.direction.push_back(b.direction[t]);
    cb.position.push_back(b.position[t]);
  }
  PairedMedians pm;
  pm.trials = ca.direction.size();
  if (pm.trials == 0) return pm;
  pm.a_direction = median(ca.direction);
  pm.b_direction = median(cb.direction);
  pm.a_position = median(ca.position);
  pm.b_position = median(cb.position);
  return pm;
}

// Hyper shares the ML fit's first-order (KCR) covariance, and on long arcs the TLS plane's normal
// is nearly the ML one, so there the medians differ only by second-order terms (measured: 0.3%
// over 2000 trials at 120°) plus the sampling noise of a paired median comparison (~1–2% at 250
// trials). A 3% margin passes an equally accurate method and still fails a clearly worse one
// (Kåsa-type fits are 50% worse in position at 60°; the plane-only normal 25% worse at 30°).
constexpr double kMargin = 1.03;
constexpr int kTrials = 250;

TEST(Geometric3dAccuracy, AtLeastAsAccurateAsEveryMethod) {
  const auto methods = circle3_methods();
  const std::size_t geo = find_circle3_method("geometric3d") - methods.data();
  for (const double span_deg : {30.0, 60.0, 120.0}) {
    const std::uint64_t seed = test::seed_for("Geometric3d" + std::to_string(span_deg));
    const std::vector<AxisErrors> errors = run(methods, span_deg * pi / 180, kTrials, seed);
    for (std::size_t m = 0; m < methods.size(); ++m) {
      const PairedMedians pm = paired(errors[geo], errors[m]);
      SCOPED_TRACE(methods[m].name + ", span " + std::to_string(span_deg) + "°, " +
                   std::to_string(pm.trials) + " common trials, seed " + std::to_string(seed));
      EXPECT_GE(pm.trials, static_cast<std::size_t>(kTrials / 2)) << "fails too often";
      EXPECT_LE(pm.a_direction, kMargin * pm.b_direction);
      EXPECT_LE(pm.a_position, kMargin * pm.b_position);
    }
  }
}

// On a 30° arc the plane alone fixes the normal poorly; the circle constraint of the ML fit adds
// information (measured: 17–24% smaller median direction error). Require at least 10%.
TEST(Geometric3dAccuracy, ShortArcNormalBeatsThePlaneFit) {
  const std::uint64_t seed = test::seed_for("ShortArcNormal");
  const std::vector<Circle3Method> methods{*find_circle3_method("geometric3d"),
                                           *find_circle3_method("projected:hyper")};
  const std::vector<AxisErrors> errors = run(methods, 30.0 * pi / 180, kTrials, seed);
  const PairedMedians pm = paired(errors[0], errors[1]);
  EXPECT_LT(pm.a_direction, 0.9 * pm.b_direction) << "seed " << seed;
}

// Every other method bounded from above as well: on the same trials (paired medians) its error is
// at most a stated multiple of the ML fit's. The expected ordering at 60°, σ/R = 0.01, measured
// over 250 trials (paired-median noise ~2 %):
//   direction: every method takes the normal of the TLS plane (or, constrained, of its sphere
//     fit's plane), 0.99 of the ML fit's error here: bound 1.05;
//   position: the projected geometric fits and Hyper/Pratt/Taubin/Karimäki (KCR to first order)
//     1.007-1.009: bound 1.05; Riemann 1.028: bound 1.08; the Kåsa-type fits (projected Kåsa and
//     Thomas, constrained: the essential bias) 1.57: between 1.3 and 1.75, clearly the worst.
struct PositionBounds {
  double lo, hi;
};
PositionBounds position_bounds(const std::string& method) {
  if (method == "projected:kasa" || method == "projected:thomas" || method == "constrained") {
    return {1.3, 1.75};
  }
  if (method == "projected:riemann") return {1.0 / kMargin, 1.08};
  return {1.0 / kMargin, 1.05};
}

TEST(Geometric3dAccuracy, EveryMethodBoundedFromAbove) {
  const auto methods = circle3_methods();
  const std::size_t geo = find_circle3_method("geometric3d") - methods.data();
  const std::uint64_t seed = test::seed_for("Geometric3dUpper");
  const std::vector<AxisErrors> errors = run(methods, 60.0 * pi / 180, kTrials, seed);
  for (std::size_t m = 0; m < methods.size(); ++m) {
    if (m == geo) continue;
    const PairedMedians pm = paired(errors[geo], errors[m]);
    SCOPED_TRACE(methods[m].name + ", seed " + std::to_string(seed));
    EXPECT_LE(pm.b_direction, 1.05 * pm.a_direction);
    const PositionBounds bounds = position_bounds(methods[m].name);
    EXPECT_LE(pm.b_position, bounds.hi * pm.a_position);
    EXPECT_GE(pm.b_position, bounds.lo * pm.a_position);
  }
}

}  // namespace
}  // namespace arcid
