#include "arcid/fitters/circle3/geometric3d.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "../iteration.hpp"
#include "../scatter.hpp"
#include "arcid/fitters/circle2/chernov_lesort.hpp"
#include "run_circle3_fit.hpp"

namespace arcid {
namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// The circle (c, n, R) in normalized coordinates, with the frame (e₁, e₂, n) its steps are taken
// in: δ = (α, β, γ, a, b, δR) moves the centre by α e₁ + β e₂ + γ n, turns the normal to
// (n + a e₁ + b e₂)/‖·‖ (two tangent degrees of freedom: no gauge) and adds δR to R.
struct Circle3State {
  Eigen::Vector3d c = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::UnitZ();
  double r = 0;
};

// Everything one pass over the points gives at a state. With d_i = q_i − c in the frame,
// (x_i, y_i, h_i), ρ_i = √(x_i² + y_i²), (u_i, v_i) = (x_i, y_i)/ρ_i and e_i = ρ_i − R, the
// two residuals (h_i, e_i) have the Jacobian rows
//   ∂h_i/∂δ = (0, 0, −1, x_i, y_i, 0),   ∂e_i/∂δ = (−u_i, −v_i, 0, −h_i u_i, −h_i v_i, −1)
// (the normal's turn changes h by a x + b y and ρ by −h (a u + b v), as (u, v, 0) ⊥ n), so JᵀJ
// and Jᵀr are sums of products of these per-point quantities: no 2n×6 Jacobian. A point on the
// axis (ρ_i = 0) has no radial direction and gets u_i = v_i = 0, a subgradient of ρ_i.
//
// The pass also gives the second-order part Σ h_i ∇²h_i + e_i ∇²e_i of the Hessian of F/2, in
// closed form from the exact h(δ) = ((h − γ) + a(x − α) + b(y − β))/√(1 + a² + b²) and
// ρ(δ)² = |d(δ)|² − h(δ)². Gauss–Newton without it converges only linearly here, at a rate near
// 1 on noisy arcs (measured 0.83 per iteration on the benchmark's 60° arc, σ = 0.06 R, > 100
// iterations): the tilt of the plane about the arc's tangent is fixed only by the sagitta, and
// the normal's own curvature (∂²h/∂a² = −h) is of the same size as JᵀJ along it. With the full
// Hessian the iteration is Newton's, quadratic near the minimum.
struct Circle3Pass {
  double cost = 0;                      // F = Σ h_i² + e_i²
  Matrix6d jtj = Matrix6d::Identity();  // JᵀJ / n (positive semi-definite: the damping's scale)
  Matrix6d hessian = Matrix6d::Identity();  // (JᵀJ + Σ r ∇²r) / n = ∇²(F/2n)
  Vector6d jtr = Vector6d::Zero();          // Jᵀr / n = ∇(F/2n)
  Eigen::Vector3d e1, e2;                   // the frame of the next step
};

Circle3Pass circle3_pass(Points3 points, const Normalization3& norm, const Circle3State& s) {
  Circle3Pass pass;
  pass.e1 = s.n.unitOrthogonal();
  pass.e2 = s.n.cross(pass.e1);
  const double inv_scale = 1.0 / norm.scale;
  double su = 0, sv = 0, suu = 0, suv = 0, svv = 0;          // radial directions
  double shuu = 0, shuv = 0, shvv = 0;                       // centre × turn, ρ rows
  double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;          // turn, h rows
  double shhuu = 0, shhuv = 0, shhvv = 0, shu = 0, shv = 0;  // turn, ρ rows
  double sh = 0, shh = 0, sue = 0, sve = 0, se = 0, see = 0;
  // Σ e ∇²ρ, with w = e/ρ: ∇²ρ = (∇²(ρ²)/2 − ∇ρ∇ρᵀ)/ρ.
  double w_cc11 = 0, w_cc12 = 0, w_cc22 = 0;  // centre × centre
  double w_ct11 = 0, w_ct12 = 0, w_ct22 = 0;  // centre (α, β) × turn (a, b); (β, a) = (α, b)
  double w_tt11 = 0, w_tt12 = 0, w_tt22 = 0;  // turn × turn
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const Eigen::Vector3d d = (points.col(i) - norm.centroid) * inv_scale - s.c;
    const double x = pass.e1.dot(d), y = pass.e2.dot(d), h = s.n.dot(d);
    const double rho = std::sqrt(x * x + y * y);  // no overflow: |d| ≲ 1e12 (runaway bound)
    const double inv_rho = rho > 0.0 ? 1.0 / rho : 0.0;
    const double u = x * inv_rho, v = y * inv_rho, e = rho - s.r;
    const double hu = h * u, hv = h * v;
    su += u;
    sv += v;
    suu += u * u;
    suv += u * v;
    svv += v * v;
    shuu += hu * u;
    shuv += hu * v;
    shvv += hv * v;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    syy += y * y;
    shhuu += hu * hu;
    shhuv += hu * hv;
    shhvv += hv * hv;
    shu += hu;
    shv += hv;
    sh += h;
    shh += h * h;
    sue += u * e;
    sve += v * e;
    se += e;
    see += e * e;
    const double w = e * inv_rho, wh = w * h, whh = wh * h, erho = e * rho;
    w_cc11 += w * (1.0 - u * u);
    w_cc12 -= w * u * v;
    w_cc22 += w * (1.0 - v * v);
    w_ct11 += wh * (1.0 - u * u);
    w_ct12 -= wh * u * v;
    w_ct22 += wh * (1.0 - v * v);
    w_tt11 += whh * (1.0 - u * u) - erho * u * u;
    w_tt12 -= (whh + erho) * u * v;
    w_tt22 += whh * (1.0 - v * v) - erho * v * v;
  }
  const auto count = static_cast<double>(points.cols());
  pass.cost = shh + see;
  // Order (α, β, γ, a, b, R).
  pass.jtj << suu, suv, 0, shuu, shuv, su,             //
      suv, svv, 0, shuv, shvv, sv,                     //
      0, 0, count, -sx, -sy, 0,                        //
      shuu, shuv, -sx, sxx + shhuu, sxy + shhuv, shu,  //
      shuv, shvv, -sy, sxy + shhuv, syy + shhvv, shv,  //
      su, sv, 0, shu, shv, count;
  // Σ h ∇²h: ∂²h/∂a² = ∂²h/∂b² = −h, ∂²h/∂a∂α = ∂²h/∂b∂β = −1; plus Σ e ∇²e (γ × turn: Σ e u,
  // Σ e v).
  Matrix6d second = Matrix6d::Zero();
  second(0, 0) = w_cc11;
  second(0, 1) = w_cc12;
  second(1, 1) = w_cc22;
  second(0, 3) = w_ct11 - sh;
  second(0, 4) = w_ct12;
  second(1, 3) = w_ct12;
  second(1, 4) = w_ct22 - sh;
  second(2, 3) = sue;
  second(2, 4) = sve;
  second(3, 3) = w_tt11 - shh;
  second(3, 4) = w_tt12;
  second(4, 4) = w_tt22 - shh;
  pass.jtj /= count;
  pass.hessian = pass.jtj + second.selfadjointView<Eigen::Upper>().toDenseMatrix() / count;
  // ∂F/2∂a = Σ h x − h u e = Σ h u (ρ − e) = R Σ h u, and likewise for b.
  pass.jtr << -sue, -sve, -sh, s.r * shu, s.r * shv, -se;
  pass.jtr /= count;
  return pass;
}

Circle3State step(const Circle3State& s, const Circle3Pass& at, const Vector6d& delta) {
  Circle3State t;
  t.c = s.c + delta[0] * at.e1 + delta[1] * at.e2 + delta[2] * s.n;
  t.n = (s.n + delta[3] * at.e1 + delta[4] * at.e2).normalized();
  t.r = s.r + delta[5];
  return t;
}

// The gradient's components in units of length: the normal's (a, b) are turns, whose gradient
// R Σ h u carries one more length than the centre's and radius's; dividing by max(1, R) makes
// its rounding floor (~ε·R² for a large circle) comparable to theirs (~ε·R).
double gradient_size(const Vector6d& jtr, double r) {
  const double turn_scale = 1.0 / std::max(1.0, std::abs(r));
  return std::max({jtr.head<3>().cwiseAbs().maxCoeff(), std::abs(jtr[5]),
                   std::abs(jtr[3]) * turn_scale, std::abs(jtr[4]) * turn_scale});
}

// As lm's default in 2D (Circle2LmOptions::gradient_tolerance): ~4500 ulps above the gradient's
// rounding floor, so reachable, and the minimum is then located to ~tolerance / (smallest
// eigenvalue of JᵀJ/n). Where it is out of reach, the LM damping ends the fit once no step can
// decrease F at the rounding level.
constexpr double kGradientTolerance = 1e-12;
// Initial damping of the scaled Hessian (diagonal ≈ 1 near a small-residual minimum), as lm's
// in 2D.
constexpr double kInitialLambda = 0.01;

struct Solution {
  Circle3State state;
  double cost = 0;
  int iterations = 0;
  detail::IterationStop stop = detail::IterationStop::cap;
  bool runaway = false;     // the circle left the data's neighbourhood: line-like
  bool non_finite = false;  // the cost at the start is not finite: no iteration
};

// Damped Newton on (c, n, R) from `start`, with Marquardt's damping of the full Hessian H: each
// trial is one pass (its pass is the next iteration's if accepted). The system is solved scaled,
// (DHD + λI) D⁻¹δ = −Dg with D = diag(JᵀJ)^−½, which makes λ independent of the parameters'
// units (the turns' column grows like R). Normal equations, not QR: the step's accuracy only sets
// the speed of convergence; the minimum is fixed by the gradient test, whose sums are formed from
// the residuals directly.
Solution solve_damped_newton(Points3 points, const Normalization3& norm, const Circle3State& start,
                             int max_iterations) {
  Solution sol;
  sol.state = start;
  Circle3Pass pass = circle3_pass(points, norm, start);
  if (!std::isfinite(pass.cost) || !pass.jtr.allFinite()) {
    sol.cost = pass.cost;
    sol.non_finite = true;
    return sol;
  }
  const auto n = static_cast<double>(points.cols());
  detail::LmDamping damping(kInitialLambda);
  using Trial = detail::LmDamping::Trial;
  const auto trial_step = [&](double lambda) {
    const Vector6d d = pass.jtj.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
    Matrix6d a = d.asDiagonal() * pass.hessian * d.asDiagonal();
    a.diagonal().array() += lambda;
    const Eigen::LLT<Matrix6d> llt(a);
    if (llt.info() != Eigen::Success) return Trial::rejected;
    const Vector6d delta = d.asDiagonal() * llt.solve(-(d.asDiagonal() * pass.jtr));
    const Circle3State trial = step(sol.state, pass, delta);
    if (!(trial.r > 0.0) || !trial.c.allFinite() || !trial.n.allFinite()) return Trial::rejected;
    const Circle3Pass trial_pass = circle3_pass(points, norm, trial);
    const double predicted = -n * (2.0 * pass.jtr.dot(delta) + delta.dot(pass.hessian * delta));
    const Trial verdict = detail::judge_lm_trial(
        trial_pass.cost, pass.cost, predicted, gradient_size(trial_pass.jtr, trial.r),
        gradient_size(pass.jtr, sol.state.r), n, std::max(1.0, sol.state.r));
    if (verdict == Trial::accepted) {
      sol.state = trial;
      pass = trial_pass;
    }
    return verdict;
  };
  const auto finish = [&](detail::IterationStop stop) {
    sol.cost = pass.cost;
    sol.stop = stop;
    return sol;
  };
  while (
      !(gradient_size(pass.jtr, sol.state.r) <= kGradientTolerance * std::max(1.0, sol.state.r))) {
    if (sol.iterations == max_iterations) return finish(detail::IterationStop::cap);
    ++sol.iterations;
    if (!damping.iterate(trial_step)) return finish(detail::IterationStop::no_descent);
    if (!(sol.state.r <= detail::kMaxNormalizedRadius3 &&
          sol.state.c.norm() <= 2.0 * detail::kMaxNormalizedRadius3)) {
      sol.runaway = true;
      return finish(detail::IterationStop::cap);
    }
  }
  return finish(detail::IterationStop::gradient);
}

// Σ dist² of the normalized points (centroid 0) to their best straight line in space: the
// scatter Σ q qᵀ minus its largest eigenvalue. One pass, no copy of the points. NaN when the
// eigensolver fails (a non-finite scatter).
double best_line_cost(Points3 points, const Normalization3& norm) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(detail::normalized_scatter(points, norm),
                                                           Eigen::EigenvaluesOnly);
  if (eig.info() != Eigen::Success) return kNaN;
  return eig.eigenvalues()[0] + eig.eigenvalues()[1];
}

Circle2Fit chernov_lesort_start(Points2 points) { return fit_circle_chernov_lesort(points); }

}  // namespace

Circle3Fit fit_circle3_geometric3d(Points3 points, const Circle3Geometric3dOptions& options) {
  return detail::run_circle3_fit(points, options, [&options](const detail::Circle3KernelInput& in) {
    Circle3Fit fit;
    const Normalization3& norm = in.normalization;
    // The start is projected:<start> on the plane the prologue fitted (options.plane_fit).
    const auto solve = [&](const Circle2FitFn& start_fit, Solution& s) -> FitSummary {
      const Circle3Fit start = detail::project_and_fit_circle2(in, start_fit);
      if (!start.summary.output_written) return start.summary;
      const Circle3State from{(start.circle.center - norm.centroid) / norm.scale,
                              start.circle.normal.normalized(), start.circle.radius / norm.scale};
      s = solve_damped_newton(in.points, norm, from, options.max_iterations);
      return start.summary;
    };
    Solution best;
    const FitSummary start = solve(options.start, best);
    if (!start.output_written) {
      fit.summary = start;
      return fit;
    }
    if (best.non_finite) {
      fit.summary = fit_failure(FitStatus::numerical_failure,
                                "the cost at the start circle is not finite", best.iterations);
      return fit;
    }
    // As in 2D (circle2/geometric.hpp, no_better_than_line): from a start on the wrong side
    // of a flat sample (Chernov's W example) the iteration runs away towards the best line,
    // with F decreasing to the line's cost. A result no better than the line is retried once
    // from the Chernov–Lesort fit in the plane, which reaches the other side; if that is no
    // better either, the points are line-like and no finite circle is reported.
    const double line_cost = best_line_cost(in.points, norm);
    if (std::isnan(line_cost)) {
      fit.summary = fit_failure(FitStatus::numerical_failure,
                                "no eigen-decomposition of the points' scatter", best.iterations);
      return fit;
    }
    const auto line_like = [&](const Solution& s) { return s.runaway || !(s.cost < line_cost); };
    int iterations = best.iterations;
    if (line_like(best)) {
      Solution retry;
      if (solve(&chernov_lesort_start, retry).output_written) {
        iterations += retry.iterations;
        if (!line_like(retry)) best = retry;
      }
    }
    if (line_like(best)) {
      fit.summary = detail::runaway_to_line(iterations);
      return fit;
    }
    const Eigen::Vector3d n = best.state.n;
    const Eigen::Vector3d center = norm.unapply(best.state.c);
    fit.plane = canonical_plane(n, n.dot(center));
    fit.circle.center = center;
    fit.circle.normal = fit.plane.normal;
    fit.circle.radius = best.state.r * norm.scale;
    fit.summary = detail::stop_summary(best.stop, iterations, best.cost);
    return fit;
  });
}

}  // namespace arcid
