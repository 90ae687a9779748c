#include "arcid/kinematics/robot/kinematics.hpp"
#include "arcid/core/units.hpp"

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include "arcid/kinematics/robot/jacobian.hpp"

namespace arcid {

namespace {

Transform3 translation(const Eigen::Vector3d& p) {
  Transform3 T = Transform3::Identity();
  T.translation() = p;
  return T;
}

}  // namespace

DhChain robot_chain(const RobotGeometry& g) {
  DhChain chain;
  const Axis3 uaj = uaj_axis(g);
  const DhFrame frame0{uaj.point, Eigen::Vector3d::UnitZ(), uaj.direction};  // x₀ = z_b (seed)
  chain.base_T_first = to_transform(frame0);
  const Axis3 stj = stj_axis_neutral(g);
  const DhRowsFromAxes row1 = dh_rows_from_axes(frame0, std::span<const Axis3>(&stj, 1));
  // z₂ ∥ z₁ makes the common normal of row 2 non-unique; the seed puts O₂ at O_p.
  const DhParameters row2 = dh_row_to_point(row1.frames[1], platform_origin_neutral(g));
  chain.links = {DhLink{row1.rows[0], JointType::revolute}, DhLink{row2, JointType::revolute}};
  // The platform frame is parallel to the base frame at neutral (seed), so T_r = (b_T_2)⁻¹·Trans.
  chain.last_T_tool = forward_kinematics(chain, Eigen::Vector2d::Zero()).inverse() *
                      translation(platform_origin_neutral(g));
  return chain;
}

Transform3 base_T_platform(const RobotGeometry& g, const Eigen::Vector2d& q) {
  return rotation_about_line(uaj_axis(g), q(0)) * rotation_about_line(stj_axis_neutral(g), q(1)) *
         translation(platform_origin_neutral(g));
}

Eigen::Vector2d leg_lengths(const RobotGeometry& g, const Eigen::Vector2d& q) {
  const Transform3 T = base_T_platform(g, q);
  Eigen::Vector2d lengths;
  for (int i = 0; i < 2; ++i) {
    lengths(i) = (T * platform_point(g, i) - g.base_points[static_cast<std::size_t>(i)]).norm();
  }
  return lengths;
}

std::string_view to_string(RobotStatus status) {
  switch (status) {
    case RobotStatus::ok:
      return "ok";
    case RobotStatus::non_finite_input:
      return "non_finite_input";
    case RobotStatus::no_solution:
      return "no_solution";
    case RobotStatus::multiple_solutions:
      return "multiple_solutions";
    case RobotStatus::singular:
      return "singular";
    case RobotStatus::not_run:
      return "not_run";
  }
  return "unknown";
}

namespace {

struct NewtonResult {
  bool converged = false;
  Eigen::Vector2d q;
  int iterations = 0;
  double residual = kNaN;
};

// Newton's method on L(q) − L = 0 with the analytic Jacobian J_q = ∂L/∂q and step halving
// (the residual must decrease), so a start on the wrong side of a fold cannot run away.
NewtonResult newton(const RobotGeometry& g, const Eigen::Vector2d& lengths, Eigen::Vector2d q,
                    const ForwardOptions& o) {
  NewtonResult r;
  Eigen::Vector2d f = leg_lengths(g, q) - lengths;
  for (r.iterations = 0; r.iterations < o.max_iterations; ++r.iterations) {
    if (f.norm() <= o.length_tolerance) break;
    const Eigen::Matrix2d J = robot_state(g, q).constrained_jacobian;
    const Eigen::FullPivLU<Eigen::Matrix2d> lu(J);
    if (!lu.isInvertible()) break;
    const Eigen::Vector2d step = lu.solve(f);
    double scale = 1.0;
    bool decreased = false;
    // 30 halvings reach 1e-9 of the step: below that the start is hopeless anyway.
    for (int halving = 0; halving < 30; ++halving, scale *= 0.5) {
      const Eigen::Vector2d trial = q - scale * step;
      const Eigen::Vector2d f_trial = leg_lengths(g, trial) - lengths;
      if (f_trial.norm() < f.norm()) {
        q = trial;
        f = f_trial;
        decreased = true;
        break;
      }
    }
    if (!decreased) break;
  }
  r.q = q;
  r.residual = f.norm();
  r.converged = std::isfinite(r.residual) && r.residual <= o.length_tolerance;
  return r;
}

bool inside(const RobotWorkspace& w, const Eigen::Vector2d& q, double margin) {
  return q(0) >= w.theta_dp_deg.lo * kRadiansPerDegree - margin &&
         q(0) <= w.theta_dp_deg.hi * kRadiansPerDegree + margin &&
         q(1) >= w.theta_ie_deg.lo * kRadiansPerDegree - margin &&
         q(1) <= w.theta_ie_deg.hi * kRadiansPerDegree + margin;
}

}  // namespace

ForwardSolution solve_forward(const RobotGeometry& g, const Eigen::Vector2d& lengths,
                              const ForwardOptions& o) {
  ForwardSolution out;
  if (!lengths.allFinite() || !o.initial_guess.allFinite()) {
    out.status = RobotStatus::non_finite_input;
    out.message = "leg lengths or initial guess not finite";
    return out;
  }
  std::vector<Eigen::Vector2d> starts{o.initial_guess};
  const RobotWorkspace& w = o.workspace;
  for (int i = 0; i < o.grid_starts; ++i) {
    for (int j = 0; j < o.grid_starts; ++j) {
      const double u = o.grid_starts == 1 ? 0.5 : static_cast<double>(i) / (o.grid_starts - 1);
      const double v = o.grid_starts == 1 ? 0.5 : static_cast<double>(j) / (o.grid_starts - 1);
      starts.emplace_back(
          kRadiansPerDegree * (w.theta_dp_deg.lo + u * (w.theta_dp_deg.hi - w.theta_dp_deg.lo)),
          kRadiansPerDegree * (w.theta_ie_deg.lo + v * (w.theta_ie_deg.hi - w.theta_ie_deg.lo)));
    }
  }
  std::vector<NewtonResult> found;
  bool guess_converged = false;
  for (std::size_t s = 0; s < starts.size(); ++s) {
    const NewtonResult r = newton(g, lengths, starts[s], o);
    if (!r.converged || !inside(w, r.q, o.workspace_margin)) continue;
    bool known = false;
    for (const NewtonResult& k : found)
      known = known || (k.q - r.q).norm() <= o.same_solution_tolerance;
    if (s == 0) guess_converged = true;
    if (!known) found.push_back(r);
  }
  for (const NewtonResult& r : found) out.solutions.push_back(r.q);
  if (found.empty()) {
    out.status = RobotStatus::no_solution;
    out.message = "no angles inside the workspace reach these leg lengths";
    return out;
  }
  // Report the solution reached from the initial guess, else the one nearest to it.
  std::size_t best = 0;
  if (!guess_converged) {
    for (std::size_t k = 1; k < found.size(); ++k) {
      if ((found[k].q - o.initial_guess).norm() < (found[best].q - o.initial_guess).norm())
        best = k;
    }
  }
  out.q = found[best].q;
  out.output_written = true;
  out.iterations = found[best].iterations;
  out.residual = found[best].residual;
  if (found.size() > 1) {
    out.status = RobotStatus::multiple_solutions;
    out.message = "several angle pairs inside the workspace give these leg lengths";
  } else if (std::abs(robot_state(g, out.q).constrained_jacobian.determinant()) <
             o.singular_det_tolerance) {
    out.status = RobotStatus::singular;
    out.message = "solution on a singular curve (det J_q = 0): not locally unique";
  } else {
    out.status = RobotStatus::ok;
    out.message = "unique solution inside the workspace";
  }
  return out;
}

}  // namespace arcid
