// The moment route for the algebraic circle fits (internal): one pass over the points, then an
// O(1) solve, with a conditioning test that sends the fit to its accurate path (the streamed-QR
// SVD of algebraic_svd.hpp, or two-pass moments for Kåsa) whenever the moments would lose digits.
//
// For centred data every fit minimising 𝐀ᵀM𝐀 subject to 𝐀ᵀN𝐀 = 1 (Kåsa, Pratt, Taubin, Hyper;
// docs/benchmarks.md derives it) eliminates D from the fourth row of (M − ηN)𝐀 = 0 and leaves the
// 3×3 matrix P(η) = [[Mzz − Mz² − αMzη − βη², Muz, Mvz], [Muz, Muu − η, Muv], [Mvz, Muv, Mvv − η]]:
// η is the smallest non-negative root of det P(η) (found by Newton's method from η = 0, which
// increases monotonically to it, as in Chernov's codes), the centre solves rows 2–3 and
// R² = ‖c‖² + Mz + γη. Pratt and Hyper share α = β = 4, hence their centres; γ = +2 (Pratt),
// −2 (Hyper); Taubin α = 4, β = γ = 0; Kåsa η = 0.
#pragma once

#include <optional>
#include <utility>

#include "arcid/core/normalize.hpp"
#include "arcid/core/types.hpp"
#include "arcid/fitters/circle2/moments.hpp"
#include "arcid/fitters/circle2/run_fit.hpp"
#include "arcid/fitters/circle2_fit.hpp"

namespace arcid::detail {

// The constraint 𝐀ᵀN𝐀 = 1 in the reduced form above.
struct AlgebraicConstraint {
  double alpha = 0, beta = 0, gamma = 0;
  bool eigenvalue = true;  // false for Kåsa: η = 0
};
inline constexpr AlgebraicConstraint kKasaConstraint{0, 0, 0, false};
inline constexpr AlgebraicConstraint kPrattConstraint{4, 4, 2, true};
inline constexpr AlgebraicConstraint kHyperConstraint{4, 4, -2, true};
inline constexpr AlgebraicConstraint kTaubinConstraint{4, 0, 0, true};

// Means of the power sums of d = p − o about the data point o = points.col(origin): E[d_u],
// E[d_v], E[d_u²], E[d_u d_v], E[d_v²], E[d_u z], E[d_v z], E[z²] with z = ‖d‖², and the rms
// radius about the centroid (`scale`). `usable` is false for a non-finite sum (NaN/Inf input or
// overflow), a squared spread outside [1e-120, 1e120] (its square leaves the normal range) or
// points that may coincide: the full prologue then reports those cases exactly. n ≥ 1.
struct PowerSums {
  Eigen::Vector2d origin;
  double mu = 0, mv = 0, Euu = 0, Euv = 0, Evv = 0, Euz = 0, Evz = 0, Ezz = 0;
  double scale = 0;
  bool usable = false;
};
PowerSums power_sums_about(Points2 points, Eigen::Index origin);

// Centred, normalized moments from one pass, and the absolute rounding error bound `rounding` of
// each of them (normalized units). `usable` is false when the one-pass route cannot be trusted
// before any solve: fewer points than `min_points`, a non-finite sum (NaN/Inf input or overflow),
// a spread outside [1e-60, 1e60] (its fourth power leaves the normal range) or points that may
// coincide; the caller then runs the full prologue, which reports those cases exactly.
struct OnePassMoments {
  Normalization2 normalization;
  CircleMoments moments;
  double rounding = 0;
  bool usable = false;
};
OnePassMoments one_pass_moments(Points2 points, Eigen::Index min_points);

// The fit from moments in normalized coordinates (final_cost η, as the SVD route), or nullopt
// when the first-order error bound of the centre or radius propagated from `rounding` exceeds
// kMomentRouteTolerance · max(1, R), or Newton's method does not rise monotonically to a root
// below the 2×2 block's spectrum. With check = false (Kåsa's two-pass fallback, η = 0 only) the
// solve is returned whatever its conditioning, except on collinear points (degenerate_input).
std::optional<Circle2Fit> fit_from_moments(const CircleMoments& m, double rounding,
                                           const AlgebraicConstraint& constraint, bool check);

// Error bound, relative to max(1, R) in normalized units, above which the moment route is not
// taken. The bound is first order and worst case (every moment off by its full `rounding`, all
// contributions adding up). Measured on 270 arcs (20–360°, σ 1e-4–0.06 R, N 20–10⁴) against
// the SVD route, the difference was 2 to 10⁶ times below the bound (tightest on full circles,
// where the bound is ~5e-14) and at most 8e-14 R wherever the bound was below 1e-11: accepting
// bounds up to 1e-11 keeps the route an order inside the 1e-12 R at which the routes are tested
// to agree (docs/benchmarks.md).
inline constexpr double kMomentRouteTolerance = 1e-11;

// Summary message of a fit that took the moment route; the accurate paths keep their own.
inline constexpr const char* kMomentRouteMessage = "closed form (one-pass moments)";

// The algebraic fit: the moment route when it is well conditioned, otherwise `accurate`, a
// run_circle2_fit kernel (the SVD or two-pass path) with the same minimum point count.
template <typename Kernel>
Circle2Fit run_algebraic_fit(Points2 points, Eigen::Index min_points,
                             const AlgebraicConstraint& constraint, Kernel&& accurate) {
  const OnePassMoments one_pass = one_pass_moments(points, min_points);
  if (one_pass.usable) {
    if (auto fit = fit_from_moments(one_pass.moments, one_pass.rounding, constraint, true)) {
      return finish_circle2_fit(*fit, one_pass.normalization);
    }
  }
  return run_circle2_fit(points, min_points, accurate);
}

// The same, after `options.validate()`: options out of range give invalid_options before the
// points are read.
template <typename Options, typename Kernel>
Circle2Fit run_algebraic_fit(Points2 points, const Options& options, Eigen::Index min_points,
                             const AlgebraicConstraint& constraint, Kernel&& accurate) {
  if (const OptionsError bad = options.validate()) {
    Circle2Fit out;
    out.summary = fit_failure(FitStatus::invalid_options, *bad);
    return out;
  }
  return run_algebraic_fit(points, min_points, constraint, std::forward<Kernel>(accurate));
}

// The same with the built-in fitters' minimum, kCircle2MinPoints.
template <typename Options, typename Kernel>
requires requires(const Options& o) { o.validate(); }
Circle2Fit run_algebraic_fit(Points2 points, const Options& options,
                             const AlgebraicConstraint& constraint, Kernel&& accurate) {
  return run_algebraic_fit(points, options, kCircle2MinPoints, constraint,
                           std::forward<Kernel>(accurate));
}

}  // namespace arcid::detail
