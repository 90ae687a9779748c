#include "arcid/fitters/circle2/chernov_lesort.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "../iteration.hpp"
#include "arcid/fitters/circle2/run_fit.hpp"
#include "geometric.hpp"
#include "start.hpp"

namespace arcid {
namespace {

// (A, D, ϑ) of the header's parametrisation, in normalized coordinates.
struct AlgebraicCircle {
  double A = 0, D = 0, angle = 0;
  // E = √(1 + 4AD) = √(B² + C²); NaN off the admissible set 1 + 4AD > 0.
  [[nodiscard]] double E() const { return std::sqrt(1.0 + 4.0 * A * D); }
  [[nodiscard]] bool admissible() const {
    return std::isfinite(A) && std::isfinite(D) && std::isfinite(angle) && 1.0 + 4.0 * A * D > 0.0;
  }
};

AlgebraicCircle from_circle(const Circle2& c) {
  // A = 1/(2R) > 0, (B, C) = −2A·c, D = (‖c‖² − R²)/(2R); then B² + C² − 4AD = 1.
  AlgebraicCircle q;
  q.A = 0.5 / c.radius;
  q.D = 0.5 * (c.center.squaredNorm() - c.radius * c.radius) / c.radius;
  q.angle = std::atan2(-c.center.y(), -c.center.x());
  return q;
}

// Centre −(B, C)/2A and radius 1/(2|A|); non-finite at A = 0 (a line), which
// plausible_normalized_circle rejects.
Eigen::Vector3d to_abR(const AlgebraicCircle& q) {
  const double E = q.E();
  return {-E * std::cos(q.angle) / (2.0 * q.A), -E * std::sin(q.angle) / (2.0 * q.A),
          0.5 / std::abs(q.A)};
}

struct DistancePass {
  double cost = 0;                                    // F = Σ d_i²
  Eigen::Matrix3d jtj = Eigen::Matrix3d::Identity();  // JᵀJ / n
  Eigen::Vector3d jtd = Eigen::Vector3d::Zero();      // Jᵀd / n
};

// With Q_i = √(1 + 4A·P_i) = 2|A|·r_i (r_i the distance to the centre), ∂d/∂P = 1/Q and the
// explicit ∂d/∂A = −d²/Q, so the Jacobian row is (∂P/∂A − d², ∂P/∂D, ∂P/∂ϑ)/Q with
//   ∂P/∂A = z + 2D·s/E,  ∂P/∂D = 1 + 2A·s/E,  ∂P/∂ϑ = E·t,
//   s = x cos ϑ + y sin ϑ,  t = −x sin ϑ + y cos ϑ.
// At a point on the centre (Q = 0) the distance is not differentiable; as in geometric_pass it
// gets the zero subgradient.
DistancePass distance_pass(Points2 points, const Normalization2& normalization,
                           const AlgebraicCircle& q) {
  const double inv_scale = 1.0 / normalization.scale;
  const double E = q.E(), c = std::cos(q.angle), s = std::sin(q.angle);
  const double B = E * c, C = E * s;
  DistancePass pass;
  pass.jtj.setZero();
  for (Eigen::Index i = 0; i < points.cols(); ++i) {
    const double x = (points(0, i) - normalization.centroid.x()) * inv_scale;
    const double y = (points(1, i) - normalization.centroid.y()) * inv_scale;
    const double z = x * x + y * y;
    const double P = q.A * z + B * x + C * y + q.D;
    // 1 + 4AP = 4A²r² ≥ 0 exactly; rounding can make it slightly negative at the centre.
    const double Q = std::sqrt(std::max(0.0, 1.0 + 4.0 * q.A * P));
    const double d = 2.0 * P / (1.0 + Q);
    pass.cost += d * d;
    if (!(Q > 0.0)) continue;
    const double sx = x * c + y * s, tx = -x * s + y * c;
    const Eigen::Vector3d row =
        Eigen::Vector3d(z + 2.0 * q.D * sx / E - d * d, 1.0 + 2.0 * q.A * sx / E, E * tx) / Q;
    pass.jtj.noalias() += row * row.transpose();
    pass.jtd += row * d;
  }
  const double inv_n = 1.0 / static_cast<double>(points.cols());
  pass.jtj *= inv_n;
  pass.jtd *= inv_n;
  return pass;
}

using detail::IterationStop;

// Levenberg–Marquardt on (A, D, ϑ) from q until the shared gradient rule holds, no step lowers F,
// or `iterations` reaches the cap. Updates q, pass and iterations in place.
IterationStop descend(Points2 p, const Normalization2& norm,
                      const Circle2ChernovLesortOptions& options, AlgebraicCircle& q,
                      DistancePass& pass, int& iterations) {
  // The shared stopping rule is stated in (a, b, R); at A → 0 that circle is not finite, and
  // the iteration continues (it cannot stop at a line unless no step decreases F).
  const auto converged = [&] {
    const Eigen::Vector3d abR = to_abR(q);
    if (detail::runaway_circle(abR)) return false;
    const detail::GeometricPass g = detail::geometric_pass(p, norm, abR);
    return detail::gradient_converged(g.jtg, abR[2], options.gradient_tolerance);
  };
  detail::LmDamping damping(options.initial_lambda);
  const double n = static_cast<double>(p.cols());
  using Trial = detail::LmDamping::Trial;
  const auto trial_step = [&](double lambda) {
    Eigen::Matrix3d M = pass.jtj;
    M.diagonal().array() += lambda;
    const Eigen::Vector3d step = M.llt().solve(-pass.jtd);
    const AlgebraicCircle trial{q.A + step[0], q.D + step[1], q.angle + step[2]};
    if (!trial.admissible()) return Trial::rejected;
    const DistancePass trial_pass = distance_pass(p, norm, trial);
    // d_i = 2P_i/(1 + Q_i) carries a few ulps of P's largest term, ~max(1, |D|).
    const double predicted = -n * (2.0 * pass.jtd.dot(step) + step.dot(pass.jtj * step));
    const Trial verdict = detail::judge_lm_trial(
        trial_pass.cost, pass.cost, predicted, trial_pass.jtd.cwiseAbs().maxCoeff(),
        pass.jtd.cwiseAbs().maxCoeff(), n, std::max(1.0, std::abs(q.D)));
    if (verdict == Trial::accepted) {
      q = trial;
      pass = trial_pass;
    }
    return verdict;
  };
  while (!converged()) {
    if (iterations >= options.max_iterations) return IterationStop::cap;
    ++iterations;
    if (!damping.iterate(trial_step)) return IterationStop::no_descent;
  }
  return IterationStop::gradient;
}

}  // namespace

Circle2Fit fit_circle_chernov_lesort(Points2 points, const Circle2ChernovLesortOptions& options) {
  return detail::run_circle2_fit(points, options, [&](Points2 p, const Normalization2& norm) {
    Circle2Fit fit = detail::start_circle(p, norm, options.start);
    if (!fit.summary.output_written) return fit;
    AlgebraicCircle q = from_circle(fit.circle);
    DistancePass pass = distance_pass(p, norm, q);
    int iterations = 0;
    IterationStop stop = descend(p, norm, options, q, pass, iterations);
    // A descent can end at a stationary point that fits worse than the best straight line: a
    // local minimum, or (symmetric data from a symmetric start, e.g. the W example from Kåsa's
    // small circle) a saddle the iterates cannot leave because the symmetry holds them on it.
    // Lines are interior points here, so the TLS line (A = 0, D = 0 through the centroid) is a
    // start like any other: from it the first steps bend towards whichever side fits better,
    // and the descent ends at a circle better than every line or at the line itself.
    const detail::TlsLine line = detail::best_line(p, norm);
    if (stop != IterationStop::cap && !(pass.cost < line.cost)) {
      AlgebraicCircle from_line{0.0, 0.0, std::atan2(line.normal.y(), line.normal.x())};
      DistancePass line_pass = distance_pass(p, norm, from_line);
      stop = descend(p, norm, options, from_line, line_pass, iterations);
      if (line_pass.cost < pass.cost) {
        q = from_line;
        pass = line_pass;
      }
    }
    const Eigen::Vector3d abR = to_abR(q);
    if (detail::runaway_circle(abR) || !(pass.cost < line.cost)) {
      fit.summary = fit_failure(FitStatus::degenerate_input,
                                "no finite circle: the best fit is, or is no better than, a line",
                                iterations);
      return fit;
    }
    fit.circle = {abR.head<2>(), abR[2]};
    fit.summary = detail::stop_summary(stop, iterations, pass.cost);
    return fit;
  });
}

}  // namespace arcid
