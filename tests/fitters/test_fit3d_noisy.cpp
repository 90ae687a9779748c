// Seeded Monte Carlo: geometric3d (the ML circle in space) is at least as accurate as every other
// registered 3D circle method in median axis error, and clearly better where theory says so.
#include <gtest/gtest.h>

#include <algorithm>
#include <boost/random/mersenne_twister.hpp>
#include <numbers>
#include <string>
#include <vector>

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
  std::vector<double> direction;  // rad, modulo sign
  std::vector<double> position;   // distance of the fitted centre from the true axis line
};

// Errors of every circle method (svd plane: all plane methods give the same TLS plane to 1e-11)
// on the same seeded noisy arcs of random circles, R = 100, 25 points, σ = 1 (σ/R = 0.01).
std::vector<AxisErrors> run(double span, int trials, std::uint64_t seed) {
  const auto methods = circle3_methods();
  const PlaneMethod& plane = *find_plane_method("svd");
  std::vector<AxisErrors> errors(methods.size());
  boost::random::mt19937_64 engine(seed);
  for (int t = 0; t < trials; ++t) {
    Circle3 truth = test::random_circle3(engine);
    truth.radius = 100.0;
    const Eigen::Matrix3Xd p =
        test::add_noise(test::arc3_points(truth, 0.0, span, 25), 1.0, seed + 1 + t);
    for (std::size_t m = 0; m < methods.size(); ++m) {
      const Circle3Fit fit = methods[m].fit(p, plane);
      EXPECT_EQ(fit.summary.status, FitStatus::ok)
          << methods[m].name << " trial " << t << ": " << fit.summary.message;
      if (!fit.summary.ok()) continue;
      errors[m].direction.push_back(test::angle_modulo_sign(fit.circle.normal, truth.normal));
      const Eigen::Vector3d w = fit.circle.center - truth.center;
      errors[m].position.push_back((w - truth.normal * truth.normal.dot(w)).norm());
    }
  }
  return errors;
}

// Hyper shares the ML fit's first-order (KCR) covariance, and on long arcs the TLS plane's normal
// is nearly the ML one, so there the medians differ only by second-order terms (measured: 0.3%
// over 2000 trials at 120°) plus the sampling noise of a paired median comparison at 400 trials
// (~1–2%). A 3% margin passes an equally accurate method and still fails a clearly worse one
// (Kåsa-type fits are 50% worse in position at 60°; the plane-only normal 25% worse at 30°).
constexpr double kMargin = 1.03;
constexpr int kTrials = 400;

TEST(Geometric3dAccuracy, AtLeastAsAccurateAsEveryMethod) {
  const auto methods = circle3_methods();
  const std::size_t geo = find_circle3_method("geometric3d") - methods.data();
  for (const double span_deg : {30.0, 60.0, 120.0}) {
    const std::uint64_t seed = test::seed_for("Geometric3d" + std::to_string(span_deg));
    const std::vector<AxisErrors> errors = run(span_deg * pi / 180, kTrials, seed);
    const double geo_dir = median(errors[geo].direction);
    const double geo_pos = median(errors[geo].position);
    for (std::size_t m = 0; m < methods.size(); ++m) {
      SCOPED_TRACE(methods[m].name + ", span " + std::to_string(span_deg) + "°, seed " +
                   std::to_string(seed));
      EXPECT_LE(geo_dir, kMargin * median(errors[m].direction));
      EXPECT_LE(geo_pos, kMargin * median(errors[m].position));
    }
  }
}

// On a 30° arc the plane alone fixes the normal poorly; the circle constraint of the ML fit adds
// information (measured: 24% smaller median direction error). Require at least 10%.
TEST(Geometric3dAccuracy, ShortArcNormalBeatsThePlaneFit) {
  const std::uint64_t seed = test::seed_for("ShortArcNormal");
  const std::vector<AxisErrors> errors = run(30.0 * pi / 180, kTrials, seed);
  const auto methods = circle3_methods();
  const std::size_t geo = find_circle3_method("geometric3d") - methods.data();
  const std::size_t hyper = find_circle3_method("projected:hyper") - methods.data();
  EXPECT_LT(median(errors[geo].direction), 0.9 * median(errors[hyper].direction))
      << "seed " << seed;
}

}  // namespace
}  // namespace arcid
