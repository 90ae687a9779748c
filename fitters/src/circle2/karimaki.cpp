#include "arcid/fitters/circle2/karimaki.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "algebraic_moments.hpp"
#include "arcid/fitters/circle2/run_fit.hpp"

namespace arcid {
namespace {

// Karimäki's parameters and error matrix in normalized coordinates, O-relative.
struct Normalized {
  double rho = kNaN, phi = kNaN, d = kNaN;
  Eigen::Matrix3d W_mean = Eigen::Matrix3d::Constant(kNaN);  // W / n
  double chi2_mean = kNaN;                                   // ⟨ε²⟩ at the final parameters
  double scale = kNaN;  // of the normalization the kernel ran in
};

// Gradient rows of ε w.r.t. (ρ, φ, d) as coefficients of (r², x, y, 1) (of the ε above):
//   ∂ε/∂ρ = ½r² − d(x sin φ − y cos φ) + ½d², ∂ε/∂φ = −(1 + ρd)(x cos φ + y sin φ),
//   ∂ε/∂d = −ρ(x sin φ − y cos φ) + 1 + ρd.
Eigen::Matrix<double, 3, 4> residual_gradient(double rho, double phi, double d) {
  const double s = std::sin(phi), c = std::cos(phi), u = 1.0 + rho * d;
  Eigen::Matrix<double, 3, 4> G;
  G << 0.5, -d * s, d * c, 0.5 * d * d,  //
      0.0, -u * c, -u * s, 0.0,          //
      0.0, -rho * s, rho * c, u;
  return G;
}

// ⟨ε²⟩ = hᵀ M h for ε = h·(r², x, y, 1); clamped since it cancels to rounding on exact data.
double mean_chi2(const Eigen::Matrix4d& M, double rho, double phi, double d) {
  const double s = std::sin(phi), c = std::cos(phi), u = 1.0 + rho * d;
  const Eigen::Vector4d h(0.5 * rho, -u * s, u * c, 0.5 * rho * d * d + d);
  return std::max(0.0, h.dot(M * h));
}

// Karimäki's closed form from the raw moments M (4×4, of w = (r², x, y, 1) about O, normalized
// units) with O at `o` in normalized coordinates; `travel` (last point − first) fixes the sign.
Circle2Fit solve_karimaki(const Eigen::Matrix4d& M, const Eigen::Vector2d& o,
                          const Eigen::Vector2d& travel, const Circle2KarimakiOptions& options,
                          Normalized& result) {
  // Covariances; O is a data point, so the means are O(1) and these do not cancel badly.
  const double mr = M(0, 3), mx = M(1, 3), my = M(2, 3);
  const double Cxx = M(1, 1) - mx * mx, Cxy = M(1, 2) - mx * my, Cyy = M(2, 2) - my * my;
  const double Cxr = M(0, 1) - mx * mr, Cyr = M(0, 2) - my * mr, Crr = M(0, 0) - mr * mr;
  Circle2Fit fit;
  if (!(Crr > 0.0)) {
    fit.summary = fit_failure(FitStatus::degenerate_input, "all points equidistant from O");
    return fit;
  }
  // atan2 of the numerator and denominator picks the minimum of χ̃²(φ) (not its maximum, which
  // also solves tan 2φ = …); φ and φ + π describe the same circle.
  double phi =
      0.5 * std::atan2(2.0 * (Cxy * Crr - Cxr * Cyr), Crr * (Cxx - Cyy) - Cxr * Cxr + Cyr * Cyr);
  double s = std::sin(phi), c = std::cos(phi);
  const double kappa = (s * Cxr - c * Cyr) / Crr;
  const double delta = -kappa * mr + s * mx - c * my;
  const double q = 1.0 - 4.0 * delta * kappa;
  if (!(q > 0.0)) {
    fit.summary = fit_failure(FitStatus::numerical_failure, "1 − 4κδ ≤ 0");
    return fit;
  }
  double rho = 2.0 * kappa / std::sqrt(q);
  double d = 2.0 * delta / (1.0 + std::sqrt(q));
  // Direction: the tangent (cos φ, sin φ) points from the first point towards the last
  // (CIRCLF's direction test). (ρ, φ, d) → (−ρ, φ + π, −d) is the same circle.
  if (c * travel.x() + s * travel.y() < 0.0) {
    rho = -rho;
    d = -d;
    phi += phi > 0.0 ? -std::numbers::pi : std::numbers::pi;
  }
  Eigen::Matrix<double, 3, 4> G = residual_gradient(rho, phi, d);
  Eigen::Matrix3d W = G * M * G.transpose();
  if (options.correction) {
    // χ² = (1 + ρd)²·χ̃²: at the χ̃² minimum its gradient is χ̃²·∇(1 + ρd)², so one
    // Gauss–Newton step with the error matrix moves to the minimum of χ² to first order.
    const double chi2_tilde = mean_chi2(M, rho, phi, d) / ((1.0 + rho * d) * (1.0 + rho * d));
    const Eigen::Vector3d gradient = (1.0 + rho * d) * chi2_tilde * Eigen::Vector3d(d, 0.0, rho);
    const Eigen::Vector3d step = -W.ldlt().solve(gradient);
    if (step.allFinite()) {
      rho += step[0];
      phi += step[1];
      d += step[2];
      G = residual_gradient(rho, phi, d);
      W = G * M * G.transpose();
    }
  }
  result.rho = rho;
  result.phi = phi;
  result.d = d;
  result.W_mean = W;
  result.chi2_mean = mean_chi2(M, rho, phi, d);
  s = std::sin(phi);
  c = std::cos(phi);
  fit.circle.center = o + (d + 1.0 / rho) * Eigen::Vector2d(s, -c);
  fit.circle.radius = 1.0 / std::abs(rho);
  fit.summary = fit_success(
      options.correction ? "closed form + first-order correction" : "closed form (uncorrected)", 0,
      result.chi2_mean);
  return fit;
}

// The fit in one pass: the power sums about O (the same sums as the algebraic fits' moment route)
// give both the normalization and M, since x = (p − centroid)/s − (O − centroid)/s = (p − O)/s.
// That is the computation of the two-pass route below with the scaling after the sums instead of
// before, so the two agree to rounding; nullopt for inputs the sums cannot judge.
std::optional<Circle2Fit> one_pass_karimaki(Points2 points, Eigen::Index origin_index,
                                            const Circle2KarimakiOptions& options,
                                            Normalized& result) {
  const detail::PowerSums sums = detail::power_sums_about(points, origin_index);
  if (!sums.usable) return std::nullopt;
  const double s = sums.scale, inv_s = 1.0 / s, inv_s2 = inv_s * inv_s;
  const double inv_s3 = inv_s2 * inv_s, Ez = sums.Euu + sums.Evv;
  Eigen::Matrix4d M;
  M << sums.Ezz * inv_s2 * inv_s2, sums.Euz * inv_s3, sums.Evz * inv_s3, Ez * inv_s2,  //
      sums.Euz * inv_s3, sums.Euu * inv_s2, sums.Euv * inv_s2, sums.mu * inv_s,        //
      sums.Evz * inv_s3, sums.Euv * inv_s2, sums.Evv * inv_s2, sums.mv * inv_s,        //
      Ez * inv_s2, sums.mu * inv_s, sums.mv * inv_s, 1.0;
  const Normalization2 norm{sums.origin + Eigen::Vector2d(sums.mu, sums.mv), s};
  result.scale = s;
  const Eigen::Vector2d o = -Eigen::Vector2d(sums.mu, sums.mv) * inv_s;
  Circle2Fit fit =
      solve_karimaki(M, o, points.col(points.cols() - 1) - points.col(0), options, result);
  if (fit.summary.output_written) {
    fit.summary.message = options.correction ? "closed form + first-order correction (one pass)"
                                             : "closed form (uncorrected, one pass)";
  }
  return detail::finish_circle2_fit(fit, norm);
}

}  // namespace

KarimakiFit fit_circle_karimaki_with_covariance(Points2 points,
                                                const Circle2KarimakiOptions& options) {
  Normalized result;
  const Eigen::Index origin_index = points.cols() / 3;
  KarimakiFit out;
  std::optional<Circle2Fit> fast;
  if (!options.validate() && points.cols() >= kCircle2MinPoints) {
    fast = one_pass_karimaki(points, origin_index, options, result);
  }
  if (fast) {
    out.fit = *fast;
  } else {
    out.fit = detail::run_circle2_fit(points, options, [&](Points2 p, const Normalization2& norm) {
      const Eigen::Index n = p.cols();
      result.scale = norm.scale;
      const double inv_scale = 1.0 / norm.scale;
      const Eigen::Vector2d o = (p.col(origin_index) - norm.centroid) * inv_scale;
      // Raw moments of w_i = (r², x, y, 1) about O: every sum of CIRCLF's S1…S9 (plus ⟨1⟩).
      Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
      for (Eigen::Index i = 0; i < n; ++i) {
        const double x = (p(0, i) - norm.centroid.x()) * inv_scale - o.x();
        const double y = (p(1, i) - norm.centroid.y()) * inv_scale - o.y();
        const Eigen::Vector4d w(x * x + y * y, x, y, 1.0);
        M.selfadjointView<Eigen::Upper>().rankUpdate(w);
      }
      M = M.selfadjointView<Eigen::Upper>();
      M /= static_cast<double>(n);
      return solve_karimaki(M, o, p.col(n - 1) - p.col(0), options, result);
    });
  }
  if (!out.fit.summary.output_written) return out;

  // Back to input units: ρ scales as 1/length, d as length; φ is unchanged.
  const double scale = result.scale;
  KarimakiParameters& k = out.parameters;
  k.reference = points.col(origin_index);
  k.rho = result.rho / scale;
  k.phi = result.phi;
  k.d = result.d * scale;
  const double n = static_cast<double>(points.cols());
  k.sigma = std::isnan(options.noise_sigma)
                ? (points.cols() > 3 ? scale * std::sqrt(n * result.chi2_mean / (n - 3.0)) : kNaN)
                : options.noise_sigma;
  const Eigen::Matrix3d cov_normalized = result.W_mean.inverse() / n;  // (Σ∇ε∇εᵀ)⁻¹, unit σ
  const Eigen::Vector3d units(1.0 / scale, 1.0, scale);
  const double sigma_normalized = k.sigma / scale;
  k.covariance_rho_phi_d = sigma_normalized * sigma_normalized * units.asDiagonal() *
                           cov_normalized * units.asDiagonal();
  // Jacobian of (a, b, R) = (x₀ + (d + 1/ρ) sin φ, y₀ − (d + 1/ρ) cos φ, 1/|ρ|).
  const double s = std::sin(k.phi), c = std::cos(k.phi), arm = k.d + 1.0 / k.rho;
  const double inv_rho2 = 1.0 / (k.rho * k.rho);
  Eigen::Matrix3d J;
  J << -s * inv_rho2, arm * c, s,  //
      c * inv_rho2, arm * s, -c,   //
      -std::copysign(inv_rho2, k.rho), 0.0, 0.0;
  k.covariance_center_radius = J * k.covariance_rho_phi_d * J.transpose();
  return out;
}

Circle2Fit fit_circle_karimaki(Points2 points, const Circle2KarimakiOptions& options) {
  return fit_circle_karimaki_with_covariance(points, options).fit;
}

}  // namespace arcid
