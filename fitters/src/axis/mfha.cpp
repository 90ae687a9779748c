#include "arcid/fitters/axis/mfha.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>

#include "axis_data.hpp"

namespace arcid {
namespace {

struct HelicalAxis {
  double angle = 0.0;  // φ ∈ [0, π]
  Eigen::Vector3d direction, point;
};

Eigen::Vector3d vee(const Eigen::Matrix3d& S) { return {S(2, 1), S(0, 2), S(1, 0)}; }

HelicalAxis finite_helical_axis(const Eigen::Matrix3d& R, const Eigen::Vector3d& v) {
  HelicalAxis h;
  const Eigen::Vector3d w = vee(R - R.transpose());  // 2 sin φ n
  const double sin_phi = 0.5 * w.norm();
  const double cos_phi = 0.5 * (R.trace() - 1.0);
  h.angle = std::atan2(sin_phi, cos_phi);
  if (h.angle <= std::numbers::pi / 2) {
    h.direction = w / (2.0 * sin_phi);
  } else {  // (R + Rᵀ)/2 − cos φ I = (1 − cos φ) n nᵀ: its largest column, signed by w
    const Eigen::Matrix3d B = 0.5 * (R + R.transpose()) - cos_phi * Eigen::Matrix3d::Identity();
    Eigen::Index k = 0;
    B.diagonal().maxCoeff(&k);
    h.direction = B.col(k).normalized();
    if (h.direction.dot(w) < 0.0) h.direction = -h.direction;
  }
  const Eigen::Vector3d& n = h.direction;
  const double cot_half = sin_phi / (1.0 - cos_phi);  // cot(φ/2)
  h.point = 0.5 * (v - n.dot(v) * n) + 0.5 * cot_half * n.cross(v);
  return h;
}

}  // namespace

AxisFit fit_axis_mfha(const AxisInput& input, const AxisMfhaOptions& options) {
  detail::AxisData data;
  if (const FitSummary s = detail::prepare_axis_data(input, {3, true}, options.validate(), data);
      !s.ok()) {
    return detail::failed_axis(data, s);
  }
  std::vector<detail::Pose> poses;
  for (int k = 0; k < data.kept(); ++k) poses.push_back(data.relative(k));
  Eigen::Matrix3d directions = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d projector = Eigen::Matrix3d::Zero();
  Eigen::Vector3d points = Eigen::Vector3d::Zero();
  double weight = 0.0, weighted_angle = 0.0;
  int pairs = 0;
  for (int i = 0; i < data.kept(); ++i) {
    for (int j = i + 1; j < data.kept(); ++j) {
      const Eigen::Matrix3d R = poses[j].R * poses[i].R.transpose();
      const HelicalAxis h = finite_helical_axis(R, poses[j].t - R * poses[i].t);
      if (!(h.angle >= options.min_angle)) continue;
      const double s = std::sin(0.5 * h.angle);
      const double w = s * s;
      const Eigen::Matrix3d nn = h.direction * h.direction.transpose();
      directions += w * nn;
      const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - nn;
      projector += w * P;
      points += w * P * h.point;
      weight += w;
      weighted_angle += w * h.angle;
      ++pairs;
    }
  }
  if (pairs == 0) {
    return detail::failed_axis(data, fit_failure(FitStatus::degenerate_input,
                                                 "no frame pair rotates by the minimum angle"));
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> dir(directions);
  const Eigen::Vector3d axis = dir.eigenvectors().col(2);
  // (Σ w (I − n nᵀ)) has its smallest eigenvalue along the mean axis (0 for a perfect hinge).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> proj(projector);
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  for (int i = 1; i < 3; ++i) {
    point += proj.eigenvectors().col(i) *
             (proj.eigenvectors().col(i).dot(points) / proj.eigenvalues()[i]);
  }
  return detail::finish_axis(
      data, {point, axis}, fit_success("closed form (weighted helical axes)", 0, kNaN),
      {{"pairs", static_cast<double>(pairs)}, {"mean_angle", weighted_angle / weight}});
}

}  // namespace arcid
