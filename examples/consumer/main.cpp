// A user-defined method next to the built-in ones: the circumcircle of the first, middle and
// last points. It joins the built-in list as one more descriptor, as the experiments and
// benchmarks accept.
#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>

#include "arcid/fitters/registry.hpp"

namespace {

arcid::Circle2Fit fit_three_point(arcid::Points2 p) {
  arcid::Circle2Fit out;
  if (p.cols() < 3) {
    out.summary = arcid::fit_failure(arcid::FitStatus::too_few_points, "needs 3 points");
    return out;
  }
  const Eigen::Vector2d a = p.col(0), b = p.col(p.cols() / 2), c = p.col(p.cols() - 1);
  const double d =
      2.0 * (a.x() * (b.y() - c.y()) + b.x() * (c.y() - a.y()) + c.x() * (a.y() - b.y()));
  const Eigen::Vector2d center(
      (a.squaredNorm() * (b.y() - c.y()) + b.squaredNorm() * (c.y() - a.y()) +
       c.squaredNorm() * (a.y() - b.y())) /
          d,
      (a.squaredNorm() * (c.x() - b.x()) + b.squaredNorm() * (a.x() - c.x()) +
       c.squaredNorm() * (b.x() - a.x())) /
          d);
  out.circle = {center, (a - center).norm()};
  out.summary = arcid::fit_success("circumcircle", 0, 0.0);
  return out;
}

}  // namespace

int main() {
  std::vector<arcid::Circle2Method> methods(arcid::circle2_methods().begin(),
                                            arcid::circle2_methods().end());
  methods.push_back(
      {"three-point", arcid::MethodFamily::algebraic, 3, "user example", &fit_three_point});
  Eigen::Matrix2Xd p(2, 9);
  for (int i = 0; i < 9; ++i) {
    const double t = 0.2 + 0.3 * i;
    p.col(i) = Eigen::Vector2d(1.0 + 2.0 * std::cos(t), -3.0 + 2.0 * std::sin(t));
  }
  bool ok = true;
  for (const auto& m : methods) {
    const arcid::Circle2Fit fit = m.fit(p);
    const double err =
        (fit.circle.center - Eigen::Vector2d(1.0, -3.0)).norm() + std::abs(fit.circle.radius - 2.0);
    std::cout << m.name << ": " << arcid::to_string(fit.summary.status) << " error " << err << '\n';
    ok = ok && fit.summary.ok() && err < 1e-9;
  }
  std::cout << (ok ? "consumer: ok" : "consumer: FAILED") << '\n';
  return ok ? 0 : 1;
}
