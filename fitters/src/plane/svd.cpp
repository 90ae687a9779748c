#include "arcid/fitters/plane/svd.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <optional>

#include "../scatter.hpp"
#include "run_plane_fit.hpp"

namespace arcid {
namespace {

// The scatter route's normal is trusted when its error bound, kScatterRounding·ε·λ₃/(λ₂ − λ₁)
// (eigenvalues of S/n ascending, λ₃ the largest), is at most this. Forming S rounds each entry
// by a few ε of λ₃ (with the summation's growth, a margin of 32), and by Davis–Kahan the
// eigenvector of λ₁ moves by at most ‖ΔS‖/(λ₂ − λ₁); the symmetric QR eigensolver adds an error
// of the same kind. 1e-12 rad is the agreement tested against the SVD of the data; the bound
// asks for a gap λ₂ − λ₁ ≥ 0.7 % of λ₃, which every arc of the benchmark and the studies has
// (the 60° arc with σ = 0.06 R: 1.9 %). Below it — a nearly collinear cloud, or one nearly as
// thick as it is wide, where the normal itself is ill-determined — the SVD of the centred data
// runs, whose error is ε·σ₃/(σ₂ − σ₁)-like instead of its square.
constexpr double kScatterRounding = 32.0;
constexpr double kMaxScatterNormalError = 1e-12;

std::optional<detail::PlaneKernelResult> plane_from_scatter(Points3 points,
                                                            const Normalization3& norm) {
  const auto n = static_cast<double>(points.cols());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(
      detail::normalized_scatter(points, norm) / n);
  if (eig.info() != Eigen::Success) return std::nullopt;
  const Eigen::Vector3d& lambda = eig.eigenvalues();
  const double gap = lambda[1] - lambda[0];
  constexpr double eps = std::numeric_limits<double>::epsilon();
  if (!(kScatterRounding * eps * lambda[2] <= kMaxScatterNormalError * gap)) return std::nullopt;
  detail::PlaneKernelResult k;
  k.abcd << eig.eigenvectors().col(0), 0.0;  // through the centroid, the origin here
  k.summary = fit_success("closed form (eigenvectors of the centred scatter)", 0,
                          std::max(0.0, lambda[0]) * n);
  return k;
}

}  // namespace

PlaneFit fit_plane_svd(Points3 points, const PlaneSvdOptions& options) {
  return detail::run_plane_fit(
      points, options,
      [](const detail::NormalizedCloud& cloud) {
        detail::PlaneKernelResult k;
        // The centred data's centroid is the origin, so D = 0 in normalized coordinates.
        k.abcd << cloud.left.col(2), 0.0;
        const double s3 = cloud.singular_values[2];
        k.summary = fit_success("closed form (SVD of the centred data)", 0, s3 * s3);
        return k;
      },
      &plane_from_scatter);
}

}  // namespace arcid
