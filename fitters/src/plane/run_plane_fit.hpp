// Shared prologue/epilogue of the plane fitters (internal): validate → normalize → reject
// coincident/collinear input → kernel → map back. Kernels see centred data scaled to unit rms
// spread and return the plane there as (A, B, C, D) with A x + B y + C z + D = 0.
#pragma once

#include <Eigen/Core>
#include <Eigen/SVD>
#include <optional>
#include <string_view>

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

// The plane through three well-spread data points: the first, the one farthest from it, and the
// one farthest from the line through those two (a deterministic start for the iterative fits
// that does not depend on the SVD solution). Non-degenerate whenever the cloud is not collinear.
Eigen::Vector4d three_point_plane(const Eigen::Matrix3Xd& points);

// The distances d_i of eq. 10 for (A, B, C, D) (any scale).
Eigen::VectorXd plane_distances(const Eigen::Matrix3Xd& points, const Eigen::Vector4d& abcd);

// The state both iterative plane kernels (lm, tsvd-gn) start from: the three-point plane, its
// distances and cost, and whether that plane already interpolates the points.
struct PlaneIterate {
  Eigen::Vector4d abcd;
  Eigen::VectorXd distances;
  double cost = 0;
  bool converged = false;
};
PlaneIterate start_plane_iteration(const Eigen::Matrix3Xd& points);

// The Jacobian of the distances at `abcd` and its column scales h (all 1 without scaling): the
// iterations work with J·diag(h) and map their steps back through h.
struct ScaledPlaneJacobian {
  Eigen::MatrixXd J;  // unscaled
  Eigen::VectorXd h;
};
ScaledPlaneJacobian scaled_plane_jacobian(const Eigen::Matrix3Xd& points,
                                          const Eigen::Vector4d& abcd, bool column_scaling);

// The result of an iterative plane kernel at its last iterate `abcd`: the rank of the
// identification Jacobian there (analysed with `jacobian`), and ok with `converged_message`, or
// max_iterations when it did not converge.
PlaneKernelResult finish_iterative_plane(const Eigen::Matrix3Xd& points,
                                         const Eigen::Vector4d& abcd, bool converged,
                                         std::string_view converged_message, int iterations,
                                         double cost, const ObservabilityOptions& jacobian);

// The plane fit in the input frame from a kernel's result in normalized coordinates.
PlaneFit plane_from_kernel(const PlaneKernelResult& k, const Normalization3& norm);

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
  return plane_from_kernel(kernel(cloud), norm);
}

}  // namespace arcid::detail
