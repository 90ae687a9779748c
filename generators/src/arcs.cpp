#include "arcid/generators/arcs.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <boost/random/uniform_01.hpp>
#include <cmath>

#include "arcid/kinematics/transform.hpp"

namespace arcid::gen {

std::string_view to_string(Spacing spacing) {
  switch (spacing) {
    case Spacing::uniform:
      return "uniform";
    case Spacing::random:
      return "random";
    case Spacing::clustered_ends:
      return "clustered_ends";
  }
  return "unknown";
}

Eigen::VectorXd arc_angles(double start, double span, int n, Spacing spacing, Engine& engine) {
  Eigen::VectorXd t(std::max(n, 0));
  if (n == 1) t(0) = start;
  if (n <= 1) return t;
  for (int k = 0; k < n; ++k) {
    const double u = static_cast<double>(k) / (n - 1);
    switch (spacing) {
      case Spacing::uniform:
        t(k) = start + span * u;
        break;
      case Spacing::random:
        t(k) = start + span * boost::random::uniform_01<double>()(engine);
        break;
      case Spacing::clustered_ends:
        t(k) = start + span * 0.5 * (1.0 - std::cos(std::numbers::pi * u));
        break;
    }
  }
  if (spacing == Spacing::random) std::sort(t.begin(), t.end());
  return t;
}

std::string_view validate(const Arc2Spec& spec) {
  if (spec.n < 1) return "an arc needs n >= 1 points";
  if (!spec.circle.center.allFinite() || !std::isfinite(spec.circle.radius) ||
      !std::isfinite(spec.start) || !std::isfinite(spec.span)) {
    return "arc parameters must be finite";
  }
  if (!(spec.circle.radius > 0.0)) return "the circle radius must be > 0";
  return {};
}

std::string_view validate(const Arc3Spec& spec) {
  if (spec.n < 1) return "an arc needs n >= 1 points";
  if (!spec.axis.point.allFinite() || !spec.axis.direction.allFinite() || !spec.point.allFinite() ||
      !std::isfinite(spec.start_angle) || !std::isfinite(spec.span)) {
    return "arc parameters must be finite";
  }
  if (!(spec.axis.direction.norm() > 0.0)) return "the axis direction must be non-zero";
  const Eigen::Vector3d u = spec.axis.direction.normalized();
  const Eigen::Vector3d w = spec.point - spec.axis.point;
  if (!((w - u * u.dot(w)).norm() > 0.0)) return "the rotated point lies on the axis";
  return {};
}

Arc2Trial make_arc2_trial(const Arc2Spec& spec, const NoiseModel& noise, Engine& engine) {
  Arc2Trial trial;
  trial.truth = spec.circle;
  trial.true_angles = arc_angles(spec.start, spec.span, spec.n, spec.spacing, engine);
  const Eigen::Index n = trial.true_angles.size();
  trial.true_points.resize(2, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double t = trial.true_angles(k);
    trial.true_points.col(k) =
        spec.circle.center + spec.circle.radius * Eigen::Vector2d(std::cos(t), std::sin(t));
  }
  NoisyPoints2 noisy = add_noise(trial.true_points, noise, engine);
  trial.points = std::move(noisy.points);
  trial.outlier = std::move(noisy.outlier);
  if (!validate(spec).empty()) trial.points.setConstant(kNaN);
  return trial;
}

Arc3Trial make_arc3_trial(const Arc3Spec& spec, const NoiseModel& noise, Engine& engine) {
  Arc3Trial trial;
  const Eigen::Vector3d u = spec.axis.direction.normalized();
  const Eigen::Vector3d center = spec.axis.point + u * u.dot(spec.point - spec.axis.point);
  trial.truth = Circle3{center, u, (spec.point - center).norm()};
  trial.true_axis = Axis3{center, u};
  trial.true_angles = arc_angles(spec.start_angle, spec.span, spec.n, spec.spacing, engine);
  const Eigen::Index n = trial.true_angles.size();
  trial.true_points.resize(3, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    trial.true_points.col(k) =
        rotation_about_line(trial.true_axis, trial.true_angles(k)) * spec.point;
  }
  NoisyPoints3 noisy = add_noise(trial.true_points, noise, engine);
  trial.points = std::move(noisy.points);
  trial.outlier = std::move(noisy.outlier);
  if (!validate(spec).empty()) trial.points.setConstant(kNaN);
  return trial;
}

}  // namespace arcid::gen
