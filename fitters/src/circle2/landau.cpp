#include "arcid/fitters/circle2/landau.hpp"

#include <cmath>

#include "../iteration.hpp"
#include "arcid/fitters/circle2/run_fit.hpp"
#include "geometric.hpp"
#include "start.hpp"

namespace arcid {
namespace {

// Landau's quantities at a centre c, from one geometric pass at the previous radius estimate.
struct Iterate {
  Eigen::Vector2d center;
  double radius;             // ⟨r_i⟩
  Eigen::Vector2d gradient;  // ∇_c(F/2n) at R = ⟨r_i⟩, = c − T(c)
  double cost;               // F(c, ⟨r_i⟩)
  Eigen::Vector2d next() const { return center - gradient; }  // T(c)
};

class LandauMap {
 public:
  LandauMap(Points2 points, const Normalization2& norm) : points_(points), norm_(norm) {}

  // `reference_radius` only shifts the sums (r_i − R_ref) so that ⟨r⟩ and F do not cancel; the
  // result does not depend on it.
  Iterate operator()(const Eigen::Vector2d& c, double reference_radius) {
    ++evaluations;
    const detail::GeometricPass pass =
        detail::geometric_pass(points_, norm_, {c.x(), c.y(), reference_radius});
    const double mean_g = -pass.jtg[2];  // ⟨r_i − R_ref⟩
    const double n = static_cast<double>(points_.cols());
    Iterate it;
    it.center = c;
    it.radius = reference_radius + mean_g;
    // −⟨ũ(r − ⟨r⟩)⟩ = −⟨ũ(r − R_ref)⟩ + (⟨r⟩ − R_ref)⟨ũ⟩.
    it.gradient = pass.jtg.head<2>() + mean_g * pass.jtj.block<2, 1>(0, 2);
    it.cost = pass.cost - n * mean_g * mean_g;
    return it;
  }

  int evaluations = 0;

 private:
  Points2 points_;
  const Normalization2& norm_;
};

}  // namespace

Circle2Fit fit_circle_landau(Points2 points, const Circle2LandauOptions& options) {
  return detail::run_circle2_fit(points, options, [&](Points2 p, const Normalization2& norm) {
    Circle2Fit fit = detail::start_circle(p, norm, options.start);
    if (!fit.summary.output_written) return fit;
    LandauMap T(p, norm);
    Iterate x = T(fit.circle.center, fit.circle.radius);
    const auto converged = [&](const Iterate& it) {
      return detail::gradient_converged(Eigen::Vector3d(it.gradient.x(), it.gradient.y(), 0.0),
                                        it.radius, options.gradient_tolerance);
    };
    const auto runaway = [](const Iterate& it) {
      return detail::runaway_circle({it.center.x(), it.center.y(), it.radius});
    };
    // Passes are counted from the first step, so an exact start reports 0 iterations.
    const auto iterations = [&] { return T.evaluations - 1; };
    while (!converged(x)) {
      if (iterations() >= options.max_iterations) break;
      if (!options.accelerated) {
        x = T(x.next(), x.radius);
      } else {
        // SQUAREM S3: r = T(c) − c, v = T(T(c)) − 2T(c) + c, α = −‖r‖/‖v‖ ≤ −1,
        // c' = c − 2αr + α²v. α = −1 gives c' = T(T(c)), the plain double step.
        const Iterate x1 = T(x.next(), x.radius);
        if (converged(x1)) {
          x = x1;
          break;
        }
        const Eigen::Vector2d r = -x.gradient;
        const Eigen::Vector2d v = x.gradient - x1.gradient;
        const Eigen::Vector2d plain = x1.next();
        double alpha = v.norm() > 0.0 ? -r.norm() / v.norm() : -1.0;
        // A few halvings of α towards −1, then the plain step, which Späth's monotonicity
        // guarantees not to increase F.
        constexpr int kBacktracks = 3;
        bool accepted = false;
        for (int k = 0; k < kBacktracks && alpha < -1.0; ++k, alpha = 0.5 * (alpha - 1.0)) {
          const Iterate xp = T(x.center - 2.0 * alpha * r + alpha * alpha * v, x1.radius);
          if (std::isfinite(xp.cost) && xp.cost <= x1.cost) {
            x = xp;
            accepted = true;
            break;
          }
        }
        if (!accepted) x = T(plain, x1.radius);
      }
      if (runaway(x)) break;
    }
    if (runaway(x) || detail::no_better_than_line(p, norm, x.cost)) {
      fit.summary = detail::runaway_to_line(iterations());
      return fit;
    }
    fit.circle = {x.center, x.radius};
    fit.summary = converged(x) ? fit_success("converged (gradient)", iterations(), x.cost)
                               : fit_success("iteration limit reached", iterations(), x.cost,
                                             FitStatus::max_iterations);
    return fit;
  });
}

}  // namespace arcid
