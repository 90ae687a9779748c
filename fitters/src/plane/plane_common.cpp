#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "../iteration.hpp"
#include "../scatter.hpp"
#include "run_plane_fit.hpp"

namespace arcid::detail {

Eigen::Vector4d three_point_plane(const NormalizedPoints& q) {
  const Eigen::Vector3d p0 = q[0];
  Eigen::Index far = 0;
  double far_distance = -1.0;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double s = (q[i] - p0).squaredNorm();
    if (s > far_distance) {  // the first of equal maxima, as maxCoeff
      far_distance = s;
      far = i;
    }
  }
  const Eigen::Vector3d dir = (q[far] - p0).normalized();
  Eigen::Index off = 0;
  double off_distance = -1.0;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const Eigen::Vector3d rel = q[i] - p0;
    const double s = (rel - dir * dir.dot(rel)).squaredNorm();
    if (s > off_distance) {
      off_distance = s;
      off = i;
    }
  }
  const Eigen::Vector3d n = dir.cross(q[off] - p0).normalized();
  Eigen::Vector4d abcd;
  abcd << n, -n.dot(p0);
  return abcd;
}

double plane_cost(const NormalizedPoints& q, const Eigen::Vector4d& abcd) {
  const Eigen::Vector3d normal = abcd.head<3>();
  const double inv_g = 1.0 / normal.norm();
  double cost = 0.0;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double d = (normal.dot(q[i]) + abcd[3]) * inv_g;
    cost += d * d;
  }
  return cost;
}

PlaneIterate start_plane_iteration(const NormalizedPoints& q) {
  PlaneIterate it;
  it.abcd = three_point_plane(q);
  it.cost = plane_cost(q, it.abcd);
  it.converged = it.cost <= kPlaneExactCost;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    it.max_abs_coordinate = std::max(it.max_abs_coordinate, q[i].cwiseAbs().maxCoeff());
  }
  return it;
}

namespace {

// Row i of the distances' Jacobian (first four entries) and d_i (fifth): ∂/∂A of
// (A x + … + D)/g is x/g − r·A/g³ (and alike for B, C); ∂/∂D = 1/g.
template <typename RowVisitor>
void visit_plane_rows(const NormalizedPoints& q, const Eigen::Vector4d& abcd, RowVisitor&& visit) {
  const Eigen::Vector3d normal = abcd.head<3>();
  const double g = normal.norm();
  const double inv_g = 1.0 / g;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const Eigen::Vector3d x = q[i];
    const double r = normal.dot(x) + abcd[3];
    Eigen::Matrix<double, 5, 1> row;
    row.head<3>() = x / g - normal * (r / (g * g * g));
    row[3] = inv_g;
    row[4] = r / g;
    visit(row);
  }
}

}  // namespace

PlaneNormalSums plane_normal_sums(const NormalizedPoints& q, const Eigen::Vector4d& abcd) {
  PlaneNormalSums s;
  s.jtj.setZero();
  s.jtd.setZero();
  visit_plane_rows(q, abcd, [&s](const Eigen::Matrix<double, 5, 1>& row) {
    s.jtj.selfadjointView<Eigen::Lower>().rankUpdate(row.head<4>());
    s.jtd += row[4] * row.head<4>();
  });
  s.jtj = s.jtj.selfadjointView<Eigen::Lower>();
  return s;
}

Eigen::Vector4d plane_column_scales(const Eigen::Vector4d& squared_column_norms,
                                    bool column_scaling) {
  Eigen::Vector4d h = Eigen::Vector4d::Ones();
  if (!column_scaling) return h;
  for (int j = 0; j < 4; ++j) {
    if (squared_column_norms[j] > 0.0) h[j] = 1.0 / std::sqrt(squared_column_norms[j]);
  }
  return h;
}

PlaneQr plane_qr(const NormalizedPoints& q, const Eigen::Vector4d& abcd) {
  Eigen::Matrix<double, 4, 5> rq = Eigen::Matrix<double, 4, 5>::Zero();  // [R | Qᵀd]
  visit_plane_rows(q, abcd, [&rq](Eigen::Matrix<double, 5, 1> row) {
    for (int k = 0; k < 4; ++k) {
      if (row[k] == 0.0) continue;
      const double rho = std::sqrt(rq(k, k) * rq(k, k) + row[k] * row[k]);  // O(1) entries
      const double c = rq(k, k) / rho;
      const double s = row[k] / rho;
      for (int j = k; j < 5; ++j) {
        const double top = rq(k, j);
        rq(k, j) = c * top + s * row[j];
        row[j] = c * row[j] - s * top;
      }
    }
  });
  PlaneQr out;
  out.r = rq.leftCols<4>();
  out.qtd = rq.col(4);
  return out;
}

PlaneKernelResult finish_iterative_plane(const NormalizedPoints& q, const Eigen::Vector4d& abcd,
                                         bool converged, std::string_view converged_message,
                                         int iterations, double cost,
                                         const ObservabilityOptions& jacobian) {
  PlaneKernelResult k;
  k.jacobian_rank = analyze_jacobian(plane_qr(q, abcd).r, jacobian).rank;
  k.abcd = abcd;
  k.summary = converged ? fit_success(converged_message, iterations, cost)
                        : fit_success("iteration limit reached", iterations, cost,
                                      FitStatus::max_iterations);
  return k;
}

bool scatter_rules_out_collinear(Points3 points, const Normalization3& normalization) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(
      normalized_scatter(points, normalization), Eigen::EigenvaluesOnly);
  return eig.info() == Eigen::Success &&
         eig.eigenvalues()[1] >= kStreamedNonCollinear * eig.eigenvalues()[2];
}

Eigen::Matrix3d normalized_scatter(Points3 points, const Normalization3& normalization) {
  const double inv_scale = 1.0 / normalization.scale;
  const Eigen::Vector3d& m = normalization.centroid;
  double sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const double x = (points(0, i) - m.x()) * inv_scale;
    const double y = (points(1, i) - m.y()) * inv_scale;
    const double z = (points(2, i) - m.z()) * inv_scale;
    sxx += x * x;
    sxy += x * y;
    sxz += x * z;
    syy += y * y;
    syz += y * z;
    szz += z * z;
  }
  Eigen::Matrix3d scatter;
  scatter << sxx, sxy, sxz, sxy, syy, syz, sxz, syz, szz;
  return scatter;
}

PlaneFit plane_from_kernel(const PlaneKernelResult& k, const Normalization3& norm) {
  PlaneFit out;
  out.jacobian_rank = k.jacobian_rank;
  const double g = k.abcd.head<3>().norm();
  if (!k.summary.output_written || !k.abcd.allFinite() || !(g > 0.0)) {
    out.summary = k.summary.output_written
                      ? fit_failure(FitStatus::numerical_failure, "plane normal vanished",
                                    k.summary.iterations)
                      : k.summary;
    return out;
  }
  // n·(x − m)/s = −D/g  ⇔  n·x = n·m − s·D/g.
  const Eigen::Vector3d n = k.abcd.head<3>() / g;
  out.plane = canonical_plane(n, n.dot(norm.centroid) - norm.scale * k.abcd[3] / g);
  out.summary = k.summary;
  return out;
}

}  // namespace arcid::detail
