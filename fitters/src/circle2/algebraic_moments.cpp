#include "algebraic_moments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace arcid::detail {

PowerSums power_sums_about(Points2 points, Eigen::Index origin) {
  PowerSums out;
  const Eigen::Index n = points.cols();
  const double ox = points(0, origin), oy = points(1, origin);
  out.origin = Eigen::Vector2d(ox, oy);
  double su = 0, sv = 0, suu = 0, suv = 0, svv = 0, suz = 0, svz = 0, szz = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double du = points(0, i) - ox;
    const double dv = points(1, i) - oy;
    const double uu = du * du, vv = dv * dv;
    const double z = uu + vv;
    su += du;
    sv += dv;
    suu += uu;
    suv += du * dv;
    svv += vv;
    suz += du * z;
    svz += dv * z;
    szz += z * z;
  }
  const double inv_n = 1.0 / static_cast<double>(n);
  out.mu = su * inv_n;
  out.mv = sv * inv_n;
  out.Euu = suu * inv_n;
  out.Euv = suv * inv_n;
  out.Evv = svv * inv_n;
  out.Euz = suz * inv_n;
  out.Evz = svz * inv_n;
  out.Ezz = szz * inv_n;
  // A NaN or infinite coordinate, or overflow, makes z² and so szz non-finite.
  if (!std::isfinite(szz) || !std::isfinite(su) || !std::isfinite(sv)) return out;
  const double Cuu = out.Euu - out.mu * out.mu, Cvv = out.Evv - out.mv * out.mv;
  const double s2 = Cuu + Cvv;  // squared rms radius about the centroid
  constexpr double kSpreadLow = 1e-120, kSpreadHigh = 1e120;  // of s², so s⁴ stays normal
  if (!(s2 >= kSpreadLow && s2 <= kSpreadHigh)) return out;
  out.scale = std::sqrt(s2);
  // max |coordinate| ≤ |origin| + max |d_i| ≤ |origin| + √Σd_i²: a bound, so a fit is never
  // wrongly taken for coincident points; near the limit the full prologue decides.
  out.usable =
      !points_coincide(out.scale, std::max(std::abs(ox), std::abs(oy)) + std::sqrt(suu + svv));
  return out;
}

OnePassMoments one_pass_moments(Points2 points, Eigen::Index min_points) {
  OnePassMoments out;
  const Eigen::Index n = points.cols();
  if (n < std::max<Eigen::Index>(min_points, 1)) return out;
  // Power sums about a data point, shifted to the centroid afterwards. The middle point of an
  // ordered arc is near the centroid, so the shift cancels little; any data point is within the
  // data's diameter, and the cancellation that remains is bounded by `rounding` below.
  const PowerSums sums = power_sums_about(points, n / 2);
  if (!sums.usable) return out;
  const double ox = sums.origin.x(), oy = sums.origin.y();
  const double mu = sums.mu, mv = sums.mv;
  const double Euu = sums.Euu, Euv = sums.Euv, Evv = sums.Evv;
  const double Euz = sums.Euz, Evz = sums.Evz, Ezz = sums.Ezz, Ez = Euu + Evv;
  const double m2 = mu * mu + mv * mv;
  const double Cuu = Euu - mu * mu, Cuv = Euv - mu * mv, Cvv = Evv - mv * mv;
  const double s2 = Cuu + Cvv;
  const double s = sums.scale;
  // With z_c = z − 2(mu·u + mv·v) + m2 the squared distance from the centroid (u, v about the
  // origin point):
  const double Cuz = Euz - mu * (2.0 * Cuu + s2 + m2) - 2.0 * mv * Cuv;
  const double Cvz = Evz - mv * (2.0 * Cvv + s2 + m2) - 2.0 * mu * Cuv;
  const double Czz = Ezz - 4.0 * (mu * Euz + mv * Evz) + 2.0 * m2 * Ez +
                     4.0 * (mu * mu * Euu + 2.0 * mu * mv * Euv + mv * mv * Evv) - 3.0 * m2 * m2;
  const double inv_s2 = 1.0 / s2, inv_s3 = inv_s2 / s, inv_s4 = inv_s2 * inv_s2;
  CircleMoments& m = out.moments;
  m.n = n;
  m.Muu = Cuu * inv_s2;
  m.Muv = Cuv * inv_s2;
  m.Mvv = Cvv * inv_s2;
  m.Muz = Cuz * inv_s3;
  m.Mvz = Cvz * inv_s3;
  m.Mzz = Czz * inv_s4;
  m.Mz = m.Muu + m.Mvv;
  out.normalization.centroid = Eigen::Vector2d(ox + mu, oy + mv);
  out.normalization.scale = s;
  // Every term of the shifts above is at most a few times Ezz (Hölder, since m2 ≤ Ez ≤ √Ezz),
  // and Ezz/s⁴ ≥ 1: each normalized moment is off by at most ~16ε·Ezz/s⁴ (per-term rounding,
  // as for the SVD route; summation adds the usual random-walk growth with n).
  out.rounding = 16.0 * std::numeric_limits<double>::epsilon() * Ezz * inv_s4;
  out.usable = true;
  return out;
}

std::optional<Circle2Fit> fit_from_moments(const CircleMoments& m, double rounding,
                                           const AlgebraicConstraint& constraint, bool check) {
  const double a = m.Mzz, b = m.Muz, c = m.Mvz, d = m.Muu, e = m.Muv, f = m.Mvv, Mz = m.Mz;
  if (scatter_collinear(d, e, f)) {
    if (check) return std::nullopt;
    Circle2Fit fit;
    fit.summary = fit_failure(FitStatus::degenerate_input,
                              "points are collinear: no finite circle fits them");
    return fit;
  }
  const double alpha = constraint.alpha, beta = constraint.beta;
  const double var_z = a - Mz * Mz, cov = d * f - e * e, bc2 = b * b + c * c;
  const double p_const = b * b * f + c * c * d - 2.0 * b * c * e;
  const auto w_of = [&](double eta) { return var_z - alpha * Mz * eta - beta * eta * eta; };
  const auto q_of = [&](double eta) { return eta * eta - Mz * eta + cov; };  // det of rows 2–3
  const auto p_of = [&](double eta) { return w_of(eta) * q_of(eta) - p_const + bc2 * eta; };
  const auto dp_of = [&](double eta) {
    return (-alpha * Mz - 2.0 * beta * eta) * q_of(eta) + w_of(eta) * (2.0 * eta - Mz) + bc2;
  };
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  double eta = 0.0;
  double newton_error = 0.0;  // bound on |η − root| from evaluating det P in floating point
  if (constraint.eigenvalue && p_of(0.0) > 0.0) {
    // det P(0) ≥ 0 (P(0) is a Schur complement of the moment matrix) and det P falls to its
    // smallest root; Newton from 0 then rises to it. Converged once the step is within the
    // rounding of det P (the sum of its terms' magnitudes, a few ulps each) over its slope. A
    // step back beyond that, or a flat or rising polynomial, means the shape assumption failed:
    // leave it to the accurate path.
    constexpr int kMaxNewton = 60;
    bool converged = false;
    for (int k = 0; k < kMaxNewton && !converged; ++k) {
      const double slope = dp_of(eta);
      if (!(slope < 0.0)) break;
      const double step = -p_of(eta) / slope;
      const double terms = std::abs(w_of(eta) * q_of(eta)) + std::abs(p_const) + bc2 * eta;
      newton_error = 8.0 * kEps * terms / -slope + 4.0 * kEps * eta;
      if (!std::isfinite(step) || step < -newton_error) break;
      // After this step Newton's error is p''(ζ)·step²/(2|p'(ξ)|) for some ζ, ξ within the step
      // and the root (Taylor, p convex and falling there); once that is a quarter of the rounding
      // bound, the step confirming convergence is skipped (one of the 5–6 steps on the 60° arc).
      // p'' and p' hardly change over so short an interval, so the quarter is a wide margin.
      const double w_slope = -alpha * Mz - 2.0 * beta * eta, q_slope = 2.0 * eta - Mz;
      const double curvature =
          -2.0 * beta * q_of(eta) + 2.0 * w_slope * q_slope + 2.0 * w_of(eta);  // p''(η)
      converged = step <= newton_error ||
                  (curvature >= 0.0 && curvature * step * step <= -0.5 * slope * newton_error);
      eta += std::max(step, 0.0);
    }
    if (!converged) return std::nullopt;
  }
  const double q = q_of(eta);
  // The wanted root lies below both eigenvalues of [[Muu, Muv], [Muv, Mvv]] (interlacing), where
  // q > 0; beyond the smaller one Newton found a wrong root.
  if (check && !(q > 0.0 && eta < 0.5 * Mz)) return std::nullopt;
  const double Nu = b * (f - eta) - e * c, Nv = c * (d - eta) - e * b;
  const double cu = Nu / (2.0 * q), cv = Nv / (2.0 * q);
  const double r2 = cu * cu + cv * cv + Mz + constraint.gamma * eta;
  Circle2Fit fit;
  fit.circle.center = {cu, cv};
  fit.circle.radius = r2 >= 0.0 ? std::sqrt(r2) : kNaN;
  if (check) {
    // First-order propagation of `rounding` in every moment (and of η's own error through its
    // polynomial) to the centre and radius, as sums of absolute values.
    double d_eta = 0.0;
    if (constraint.eigenvalue) {
      const double w = w_of(eta), dw_dMz = -2.0 * Mz - alpha * eta;
      const double sensitivity = std::abs(q) + 2.0 * std::abs(Nu) + 2.0 * std::abs(Nv) +
                                 2.0 * std::abs(w * e - b * c) +
                                 std::abs(w * (f - eta) - c * c + dw_dMz * q) +
                                 std::abs(w * (d - eta) - b * b + dw_dMz * q);
      d_eta = rounding * sensitivity / std::abs(dp_of(eta)) + newton_error;
    }
    const double d_q = rounding * (std::abs(f - eta) + std::abs(d - eta) + 2.0 * std::abs(e)) +
                       std::abs(2.0 * eta - Mz) * d_eta;
    const double spread = std::abs(b) + std::abs(c) + std::abs(e);
    const double d_Nu = rounding * (std::abs(f - eta) + spread) + std::abs(b) * d_eta;
    const double d_Nv = rounding * (std::abs(d - eta) + spread) + std::abs(c) * d_eta;
    const double d_cu = (d_Nu + 2.0 * std::abs(cu) * d_q) / (2.0 * q);
    const double d_cv = (d_Nv + 2.0 * std::abs(cv) * d_q) / (2.0 * q);
    const double d_r2 = 2.0 * (std::abs(cu) * d_cu + std::abs(cv) * d_cv) + 2.0 * rounding +
                        std::abs(constraint.gamma) * d_eta;
    const double R = fit.circle.radius;
    const double bound = std::max({d_cu, d_cv, d_r2 / (2.0 * R)});
    if (!(bound <= kMomentRouteTolerance * std::max(1.0, R))) return std::nullopt;
  }
  if (constraint.eigenvalue) {
    fit.summary = fit_success(kMomentRouteMessage, 0, eta);
  } else {
    // Kåsa's objective per point ⟨(z − 2a·u − 2b·v − k)²⟩ with k = R² − a² − b² = Mz, expanded
    // in moments; clamped because the expansion cancels to rounding noise on exact data.
    const double cost = a - Mz * Mz - 4.0 * (cu * b + cv * c) +
                        4.0 * (cu * cu * d + 2.0 * cu * cv * e + cv * cv * f);
    fit.summary = fit_success(check ? kMomentRouteMessage : "closed form", 0, std::max(0.0, cost));
  }
  return fit;
}

}  // namespace arcid::detail
