// The KCR lower bound (Kanatani; Chernov & Lesort 2004) for circle and circle-in-space fitting,
// and the unit-free error q = eᵀ·KCR⁻¹·e (docs/methods.md §4).
//
// Functional model: true points on the circle, i.i.d. isotropic N(0, σ²) noise on every
// coordinate, the points' angles unknown nuisance parameters. The bound is computed from the
// TRUE points (never the noisy ones). Units: those of the points.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "arcid/core/types.hpp"
#include "arcid/experiments/records.hpp"

namespace arcid::exp {

// Cov(a, b, R) ⪰ σ²(WᵀW)⁻¹, rows w_i = (cos φ_i, sin φ_i, 1) (docs/methods.md §4.1).
Eigen::Matrix3d kcr_circle2(const Circle2& truth, const Eigen::Matrix2Xd& true_points,
                            double sigma);

// Closed form for n points uniformly covering an arc of half-angle α centred on φ = 0, in the
// continuous approximation (docs/methods.md §4.2).
Eigen::Matrix3d kcr_circle2_uniform_arc(double half_angle, int n, double sigma);

// A circle in space is (centre c ∈ R³, unit normal n, radius R): 6 parameters. Errors are
// expressed in the circle's own frame (e1, e2, n) so the bound is a plain 6×6 matrix:
//   e = (Δc·e1, Δc·e2, Δc·n, w1, w2, ΔR),
// where (w1, w2) is the small rotation that takes n to n̂: n̂ ≈ n + w × n, w = w1 e1 + w2 e2.
// Derivation (arcid, docs/kcr3d.md): each point's noise splits into the tangent (absorbed by
// its nuisance angle), the radial r_i and the normal n directions, with Jacobian rows
//   radial: (r_iᵀ, 0, 0, 1)        normal: (nᵀ, R sin φ_i, −R cos φ_i, 0)
// in (c, w1, w2, R), so KCR = σ²(Σ J_iᵀJ_i)⁻¹. e1 is chosen by circle3_frame().
struct Circle3Frame {
  Eigen::Vector3d e1, e2, n;
};
Circle3Frame circle3_frame(const Circle3& truth);
Eigen::Matrix<double, 6, 6> kcr_circle3(const Circle3& truth, const Eigen::Matrix3Xd& true_points,
                                        double sigma);
// The error vector e of an estimate, with the estimate's normal sign aligned to the truth's
// (an axis is a line: the normal's sign carries no information).
Eigen::Matrix<double, 6, 1> circle3_error(const Circle3& truth, const Circle3& estimate);
// Names of circle3_error's components, for Study::kcr_parameters: (c_e1, c_e2, c_n, w1, w2, R).
std::vector<std::string> circle3_kcr_parameters();

// Median of ‖e‖ for a zero-mean Gaussian e with covariance C (2×2: the centre block of a
// circle's bound), so a median centre error can be set against the bound like with like.
// With eigenvalues λ₁ ≥ λ₂ of C, ‖e‖² = λ₁Z₁² + λ₂Z₂² (Zᵢ standard normal) and
//   P(‖e‖ ≤ m) = ∫ φ(u)·erf(√((m² − λ₁u²)/(2λ₂))) du  over |u| ≤ m/√λ₁,
// solved for P = ½ by bisection. Against the rms bound √(tr C): isotropic C gives the median
// σ√(2 ln 2) = √(ln 2)·rms ≈ 0.833·rms; a degenerate C (λ₂ = 0) gives 0.674·√λ₁ = 0.674·rms.
// NaN when C is not a finite positive semi-definite matrix.
double gaussian_norm_median(const Eigen::Matrix2d& C);

// q = eᵀ·K⁻¹·e; NaN when K is not positive definite.
template <int N>
double mahalanobis_squared(const Eigen::Matrix<double, N, 1>& e,
                           const Eigen::Matrix<double, N, N>& K);

// Records both comparisons of one estimate's error e with its bound K: r.q = eᵀ·K⁻¹·e and, per
// parameter, r.kcr_ratio[k] = e_k² / K_kk. All stay NaN when K is not positive definite.
template <int N>
void compare_with_kcr(const Eigen::Matrix<double, N, 1>& e, const Eigen::Matrix<double, N, N>& K,
                      TrialRecord& r);

}  // namespace arcid::exp
