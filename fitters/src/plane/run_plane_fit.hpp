// Shared prologue/epilogue of the plane fitters (internal): validate → normalize → reject
// coincident/collinear input → kernel → map back. Kernels see centred data scaled to unit rms
// spread and return the plane there as (A, B, C, D) with A x + B y + C z + D = 0.
#pragma once

#include <Eigen/Core>
#include <Eigen/SVD>
#include <optional>
#include <string_view>
#include <type_traits>

#include "arcid/core/normalize.hpp"
#include "arcid/core/points.hpp"
#include "arcid/fitters/observability.hpp"
#include "arcid/fitters/plane_fit.hpp"

namespace arcid::detail {

// Points whose second singular value (of the centred, scaled data) is below this fraction of the
// first lie on a line to within 1e-9 of their extent: the plane through them is then fixed only
// up to a rotation about that line, and its normal would be rounding noise (an error of ~ε/1e-9
// rad at best). Genuine arcs are far above: a 10° arc has σ₂/σ₁ ≈ 0.04.
inline constexpr double kCollinearRatio = 1e-9;

struct NormalizedCloud {
  Eigen::Matrix3Xd points;  // (p − centroid)/scale
  Eigen::Matrix3d left;     // left singular vectors of `points`, by descending singular value
  Eigen::Vector3d singular_values;
};

struct PlaneKernelResult {
  Eigen::Vector4d abcd = Eigen::Vector4d::Constant(kNaN);  // in normalized coordinates
  FitSummary summary;
  int jacobian_rank = 0;
};

// The normalized points q_i = (p_i − centroid)/scale of the input, read in place: the iterative
// kernels pass over them once per sum instead of holding a normalized copy.
struct NormalizedPoints {
  Points3 points;
  Normalization3 normalization;
  [[nodiscard]] Eigen::Index size() const { return points.cols(); }
  [[nodiscard]] Eigen::Vector3d operator[](Eigen::Index i) const {
    return (points.col(i) - normalization.centroid) / normalization.scale;
  }
};

// The plane through three well-spread data points: the first, the one farthest from it, and the
// one farthest from the line through those two (a deterministic start for the iterative fits
// that does not depend on the SVD solution). Non-degenerate whenever the cloud is not collinear.
Eigen::Vector4d three_point_plane(const NormalizedPoints& q);

// Σ d_i² of the distances d_i of eq. 10 for (A, B, C, D) (any scale).
double plane_cost(const NormalizedPoints& q, const Eigen::Vector4d& abcd);

// The state both iterative plane kernels (lm, tsvd-gn) start from: the three-point plane, its
// cost, whether that plane already interpolates the points, and max |q_ij|.
struct PlaneIterate {
  Eigen::Vector4d abcd;
  double cost = 0;
  bool converged = false;
  double max_abs_coordinate = 0;
};
PlaneIterate start_plane_iteration(const NormalizedPoints& q);

// JᵀJ and Jᵀd of the distances' n×4 Jacobian J at `abcd`, in one pass without forming J.
struct PlaneNormalSums {
  Eigen::Matrix4d jtj;
  Eigen::Vector4d jtd;
};
PlaneNormalSums plane_normal_sums(const NormalizedPoints& q, const Eigen::Vector4d& abcd);

// The column scales h_j = 1/‖J_j‖ of eq. 8 (1 for a zero column; all 1 without scaling) from
// the squared column norms, as column_scales() without allocating.
Eigen::Vector4d plane_column_scales(const Eigen::Vector4d& squared_column_norms,
                                    bool column_scaling);

// J = Q R (R upper triangular, 4×4) and Qᵀd, accumulated one row at a time by Givens rotations:
// R has J's singular values, right singular vectors and column norms, and u_jᵀd of the thin SVD
// J = U Σ Vᵀ is (U_R)_jᵀ Qᵀd for R = U_R Σ Vᵀ, to backward-stable accuracy (normal equations
// would square the condition number, which the truncation of eq. 9 at √ε·σ₁ cannot afford).
struct PlaneQr {
  Eigen::Matrix4d r;
  Eigen::Vector4d qtd;
};
PlaneQr plane_qr(const NormalizedPoints& q, const Eigen::Vector4d& abcd);

// The result of an iterative plane kernel at its last iterate `abcd`: the rank of the
// identification Jacobian there (analysed with `jacobian`, on R of its QR, which has the same
// column norms and singular values), and ok with `converged_message`, or max_iterations when it
// did not converge.
PlaneKernelResult finish_iterative_plane(const NormalizedPoints& q, const Eigen::Vector4d& abcd,
                                         bool converged, std::string_view converged_message,
                                         int iterations, double cost,
                                         const ObservabilityOptions& jacobian);

// The plane fit in the input frame from a kernel's result in normalized coordinates.
PlaneFit plane_from_kernel(const PlaneKernelResult& k, const Normalization3& norm);

// True when the eigenvalues λ₁ ≤ λ₂ ≤ λ₃ of the centred scatter show λ₂ ≥ kStreamedNonCollinear·λ₃,
// i.e. σ₂/σ₁ ≥ 1e-6 for the centred data: forming the scatter errs by ~32ε·λ₃ ≈ 7e-15·λ₃, far
// below that, so σ₂/σ₁ is certainly above kCollinearRatio and the SVD check would pass too.
inline constexpr double kStreamedNonCollinear = 1e-12;
bool scatter_rules_out_collinear(Points3 points, const Normalization3& normalization);

// A kernel that needs no NormalizedCloud: given the points and their normalization (after the
// coincidence check), it returns a result or, when it cannot vouch for one, nothing, and the
// cloud is built for `kernel`. The default never does.
struct NoFastPath {
  std::optional<PlaneKernelResult> operator()(Points3, const Normalization3&) const {
    return std::nullopt;
  }
};

// `options.validate()` first: options out of range give invalid_options before the points are
// read.
template <typename Options, typename Kernel, typename FastPath = NoFastPath>
PlaneFit run_plane_fit(Points3 points, const Options& options, Kernel&& kernel,
                       FastPath&& fast_path = {}) {
  PlaneFit out;
  if (const OptionsError bad = options.validate()) {
    out.summary = fit_failure(FitStatus::invalid_options, *bad);
    return out;
  }
  if (auto bad = check_points(points.cols(), true, kPlaneMinPoints)) {
    out.summary = *bad;
    return out;
  }
  // One pass for finiteness, normalization and the largest coordinate.
  const PointScan<3> scan = scan_points<3>(points);
  if (auto bad = check_points(points.cols(), scan.all_finite, kPlaneMinPoints)) {
    out.summary = *bad;
    return out;
  }
  const Normalization3& norm = scan.normalization;
  if (points_coincide(norm.scale, scan.max_abs_coordinate)) {
    out.summary = fit_failure(FitStatus::degenerate_input, "all points coincide");
    return out;
  }
  if (const std::optional<PlaneKernelResult> fast = fast_path(points, norm)) {
    return plane_from_kernel(*fast, norm);
  }
  // A streamed kernel reads the points in place; the copy and its SVD are needed only when the
  // scatter cannot rule out a collinear cloud.
  constexpr bool streamed = std::is_invocable_v<Kernel&, const NormalizedPoints&>;
  if constexpr (streamed) {
    if (scatter_rules_out_collinear(points, norm)) {
      return plane_from_kernel(kernel(NormalizedPoints{points, norm}), norm);
    }
  }
  NormalizedCloud cloud;
  cloud.points = norm.apply(points);
  const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(cloud.points, Eigen::ComputeFullU);
  cloud.left = svd.matrixU();
  cloud.singular_values = svd.singularValues();
  if (!(cloud.singular_values[1] > kCollinearRatio * cloud.singular_values[0])) {
    out.summary = fit_failure(FitStatus::degenerate_input,
                              "points are collinear: the plane through them is not unique");
    return out;
  }
  if constexpr (streamed) {
    return plane_from_kernel(kernel(NormalizedPoints{points, norm}), norm);
  } else {
    return plane_from_kernel(kernel(cloud), norm);
  }
}

}  // namespace arcid::detail
