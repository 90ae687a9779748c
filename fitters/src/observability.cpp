#include "arcid/fitters/observability.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace arcid {

Eigen::VectorXd column_scales(const Eigen::Ref<const Eigen::MatrixXd>& jacobian) {
  Eigen::VectorXd h(jacobian.cols());
  for (Eigen::Index i = 0; i < jacobian.cols(); ++i) {
    const double norm = jacobian.col(i).norm();
    h[i] = norm > 0.0 ? 1.0 / norm : 1.0;
  }
  return h;
}

Observability analyze_jacobian(const Eigen::Ref<const Eigen::MatrixXd>& jacobian,
                               const ObservabilityOptions& options) {
  Observability out;
  const Eigen::Index n = jacobian.cols();
  out.column_scales = Eigen::VectorXd::Ones(n);
  out.singular_values = Eigen::VectorXd::Constant(n, kNaN);
  out.null_space = Eigen::MatrixXd::Zero(n, 0);
  if (jacobian.size() == 0 || !jacobian.allFinite()) return out;
  if (options.column_scaling) out.column_scales = column_scales(jacobian);
  const Eigen::MatrixXd scaled = jacobian * out.column_scales.asDiagonal();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(scaled, Eigen::ComputeFullV);
  // Fewer rows than columns: the missing singular values are zero.
  out.singular_values.setZero();
  out.singular_values.head(svd.singularValues().size()) = svd.singularValues();
  const Eigen::VectorXd& s = out.singular_values;
  const double threshold = options.relative_rank_tolerance * s[0];
  int p = 0;
  while (p < n && s[p] > threshold && s[p] > 0.0) ++p;
  out.rank = p;
  out.null_space.resize(n, n - p);
  for (Eigen::Index j = p; j < n; ++j) {
    out.null_space.col(j - p) =
        (out.column_scales.asDiagonal() * svd.matrixV().col(j)).normalized();
  }
  if (p == 0) return out;
  const Eigen::VectorXd nonzero = s.head(p);
  const double sigma1 = nonzero[0];
  const double sigma_p = nonzero[p - 1];
  out.condition_number = sigma1 / sigma_p;
  // Geometric mean through logarithms: the plain product of many σ_j over- or underflows.
  out.o1 = std::exp(nonzero.array().log().mean()) / std::sqrt(static_cast<double>(jacobian.rows()));
  out.o2 = sigma_p / sigma1;
  out.o3 = sigma_p;
  out.o4 = sigma_p * sigma_p / sigma1;
  out.o5 = 1.0 / nonzero.cwiseInverse().sum();
  return out;
}

Eigen::MatrixXd plane_jacobian(Points3 points, const Eigen::Vector4d& abcd) {
  const Eigen::Vector3d normal = abcd.head<3>();
  const double g = normal.norm();
  Eigen::MatrixXd J(points.cols(), 4);
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const double r = normal.dot(points.col(i)) + abcd[3];
    // ∂/∂A of (A x + … + D)/g = x/g − r·A/g³ (and alike for B, C); ∂/∂D = 1/g.
    J.row(i).head<3>() = (points.col(i) / g - normal * (r / (g * g * g))).transpose();
    J(i, 3) = 1.0 / g;
  }
  return J;
}

Eigen::MatrixXd plane_jacobian(Points3 points, const Plane3& plane) {
  Eigen::Vector4d abcd;
  abcd << plane.normal, -plane.offset;
  return plane_jacobian(points, abcd);
}

Eigen::Matrix<double, 3, 2> plane_basis(const Eigen::Vector3d& normal) {
  Eigen::Index least = 0;
  normal.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d axis = Eigen::Vector3d::Unit(least);
  Eigen::Matrix<double, 3, 2> basis;
  basis.col(0) = normal.cross(axis).normalized();
  basis.col(1) = normal.cross(basis.col(0));
  return basis;
}

Eigen::MatrixXd constrained_center_jacobian(Points3 points, const Circle3& circle) {
  const Eigen::Matrix<double, 3, 2> e = plane_basis(circle.normal.normalized());
  Eigen::MatrixXd J(points.cols(), 3);
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d w = points.col(i) - circle.center;
    J.row(i).head<2>() = -2.0 * (e.transpose() * w).transpose();
    J(i, 2) = -2.0 * circle.radius;
  }
  return J;
}

Eigen::MatrixXd circle3_jacobian(Points3 points, const Circle3& circle) {
  const Eigen::Vector3d n = circle.normal.normalized();
  const Eigen::Matrix<double, 3, 2> e = plane_basis(n);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(2 * points.cols(), 6);
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d w = points.col(i) - circle.center;
    const double h = n.dot(w);
    const Eigen::Vector3d radial = w - h * n;
    const double rho = radial.norm();
    // h = n·w: ∂h/∂c = −n, ∂h/∂n = w; ρ = ‖w − h n‖: ∂ρ/∂c = −u, ∂ρ/∂n = −h u (u = radial/ρ,
    // orthogonal to n). dn/dt_k = e_k at t = 0. A point on the axis (ρ = 0) has no radial
    // direction: its ρ row is left zero there (the residual is not differentiable).
    J.block<1, 3>(2 * i, 0) = -n.transpose();
    J.block<1, 2>(2 * i, 3) = (e.transpose() * w).transpose();
    if (rho > 0.0) {
      const Eigen::Vector3d u = radial / rho;
      J.block<1, 3>(2 * i + 1, 0) = -u.transpose();
      J.block<1, 2>(2 * i + 1, 3) = (-h * (e.transpose() * u)).transpose();
    }
    J(2 * i + 1, 5) = -1.0;
  }
  return J;
}

std::vector<RankedPoseSubset> rank_pose_subsets(const Eigen::Ref<const Eigen::MatrixXd>& jacobian,
                                                int rows_per_pose,
                                                std::span<const std::vector<int>> subsets,
                                                const ObservabilityOptions& options) {
  const Eigen::VectorXd h =
      options.column_scaling ? column_scales(jacobian) : Eigen::VectorXd::Ones(jacobian.cols());
  ObservabilityOptions unscaled = options;
  unscaled.column_scaling = false;  // the shared scaling is applied below
  const Eigen::Index poses = rows_per_pose > 0 ? jacobian.rows() / rows_per_pose : 0;
  std::vector<RankedPoseSubset> ranked;
  ranked.reserve(subsets.size());
  for (std::size_t k = 0; k < subsets.size(); ++k) {
    RankedPoseSubset r;
    r.candidate = k;
    const auto& subset = subsets[k];
    const bool valid = !subset.empty() && std::all_of(subset.begin(), subset.end(),
                                                      [&](int i) { return i >= 0 && i < poses; });
    if (valid) {
      Eigen::MatrixXd rows(static_cast<Eigen::Index>(subset.size()) * rows_per_pose,
                           jacobian.cols());
      for (std::size_t j = 0; j < subset.size(); ++j) {
        rows.middleRows(static_cast<Eigen::Index>(j) * rows_per_pose, rows_per_pose) =
            jacobian.middleRows(static_cast<Eigen::Index>(subset[j]) * rows_per_pose,
                                rows_per_pose) *
            h.asDiagonal();
      }
      const Observability o = analyze_jacobian(rows, unscaled);
      r.noise_amplification_index = o.o4;
      r.rank = o.rank;
    }
    ranked.push_back(r);
  }
  // NaN (invalid or rank 0) sorts last; stable so that ties keep candidate order.
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) {
    const bool a_ok = std::isfinite(a.noise_amplification_index);
    const bool b_ok = std::isfinite(b.noise_amplification_index);
    if (a_ok != b_ok) return a_ok;
    return a_ok && a.noise_amplification_index > b.noise_amplification_index;
  });
  return ranked;
}

}  // namespace arcid
