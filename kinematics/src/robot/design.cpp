#include "arcid/kinematics/robot/design.hpp"
#include "arcid/core/units.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "arcid/kinematics/robot/jacobian.hpp"

namespace arcid {

namespace {

std::vector<double> grid(const Interval& range, double step) {
  // The +1e-9 keeps an end that is a whole number of steps away despite rounding.
  const int n = static_cast<int>(std::floor((range.hi - range.lo) / step + 1e-9));
  std::vector<double> values;
  for (int k = 0; k <= n; ++k) values.push_back(range.lo + k * step);
  if (range.hi - values.back() > 1e-9) values.push_back(range.hi);
  return values;
}

double det_jq(const RobotGeometry& g, double dp_deg, double ie_deg) {
  return robot_state(g, Eigen::Vector2d(dp_deg * kRadiansPerDegree, ie_deg * kRadiansPerDegree))
      .constrained_jacobian.determinant();
}

// Roots of det J_q along θ_dp at fixed θ_ie: bisection inside each grid cell with a sign change.
std::vector<double> singular_crossings(const RobotGeometry& g, const std::vector<double>& dp,
                                       double ie_deg) {
  std::vector<double> roots;
  for (std::size_t k = 0; k + 1 < dp.size(); ++k) {
    double lo = dp[k], hi = dp[k + 1];
    double f_lo = det_jq(g, lo, ie_deg);
    if (f_lo * det_jq(g, hi, ie_deg) > 0.0) continue;
    // 50 halvings of a 1-2° cell: below 1e-14°, past double resolution of the angle.
    for (int it = 0; it < 50; ++it) {
      const double mid = 0.5 * (lo + hi);
      const double f_mid = det_jq(g, mid, ie_deg);
      if (f_lo * f_mid <= 0.0) {
        hi = mid;
      } else {
        lo = mid;
        f_lo = f_mid;
      }
    }
    roots.push_back(0.5 * (lo + hi));
  }
  return roots;
}

}  // namespace

DesignCheck run_design_check(const RobotGeometry& g, const DesignCheckOptions& o) {
  std::vector<double> d1s = o.d1_values, d2s = o.d2_values;
  if (d1s.empty()) d1s = {g.d1_range.lo, g.d1_mean, g.d1_range.hi};
  if (d2s.empty()) d2s = {g.d2_range.lo, g.d2_mean, g.d2_range.hi};
  DesignCheck c;
  // No grid (poses == 0, results NaN) for a step that is not positive, or so fine that the grid
  // would not fit an int.
  const double span = std::max(o.workspace.theta_dp_deg.hi - o.workspace.theta_dp_deg.lo,
                               o.workspace.theta_ie_deg.hi - o.workspace.theta_ie_deg.lo);
  if (!(o.step_deg > 0.0) || !std::isfinite(o.step_deg) || !(span / o.step_deg < 1e5)) return c;
  const std::vector<double> dp = grid(o.workspace.theta_dp_deg, o.step_deg);
  const std::vector<double> ie = grid(o.workspace.theta_ie_deg, o.step_deg);
  const double ie_mid = o.workspace.theta_ie_deg.contains(0.0)
                            ? 0.0
                            : 0.5 * (o.workspace.theta_ie_deg.lo + o.workspace.theta_ie_deg.hi);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  c.leg_length = {kInf, -kInf};
  c.a_omega_max = -kInf;
  c.a_omega_max_lowest = kInf;
  c.speed_ratio_max = -kInf;
  c.force_per_torque_max = -kInf;
  c.min_singular_value = kInf;
  for (double d1 : d1s) {
    for (double d2 : d2s) {
      const RobotGeometry gs = with_settings(g, d1, d2);
      SettingSingularity setting{d1, d2, false, kInf, {}};
      bool positive = false, negative = false;
      for (double a : dp) {
        for (double e : ie) {
          const RobotState s =
              robot_state(gs, Eigen::Vector2d(a * kRadiansPerDegree, e * kRadiansPerDegree));
          const SeedModeBounds seed = seed_mode_bounds(kinetostatic_matrix(s.inverse_jacobian));
          const ConstrainedBounds cb = constrained_bounds(s);
          const DesignPose pose{a, e, d1, d2};
          ++c.poses;
          if (s.leg_lengths.minCoeff() < c.leg_length.lo) {
            c.leg_length.lo = s.leg_lengths.minCoeff();
            c.at_shortest = pose;
          }
          if (s.leg_lengths.maxCoeff() > c.leg_length.hi) {
            c.leg_length.hi = s.leg_lengths.maxCoeff();
            c.at_longest = pose;
          }
          if (seed.a_omega_max > c.a_omega_max) {
            c.a_omega_max = seed.a_omega_max;
            c.at_a_omega_max = pose;
          }
          c.a_omega_max_lowest = std::min(c.a_omega_max_lowest, seed.a_omega_max);
          c.speed_ratio_max = std::max(c.speed_ratio_max, cb.speed_ratio_max);
          c.force_per_torque_max = std::max(c.force_per_torque_max, cb.force_per_torque_max);
          if (cb.sigma_min < c.min_singular_value) {
            c.min_singular_value = cb.sigma_min;
            c.at_min_singular_value = pose;
          }
          setting.min_sigma = std::min(setting.min_sigma, cb.sigma_min);
          positive = positive || cb.determinant > 0.0;
          negative = negative || cb.determinant < 0.0;
        }
      }
      // det J_q is continuous over the connected workspace: both signs (or an exact zero)
      // mean the singular curve det = 0 passes through it.
      setting.sign_change = (positive && negative) || setting.min_sigma == 0.0;
      setting.crossing_theta_dp_deg = singular_crossings(gs, dp, ie_mid);
      c.singular_inside_workspace = c.singular_inside_workspace || setting.sign_change;
      c.settings.push_back(setting);
    }
  }
  const DesignRequirements& r = o.requirements;
  c.seed_min_actuator_speed = r.angular_velocity * c.a_omega_max;
  c.seed_min_actuator_force = r.ankle_torque / c.a_omega_max / std::numbers::sqrt2;
  c.constrained_min_actuator_speed = r.angular_velocity * c.speed_ratio_max;
  c.grid_max_actuator_force = r.ankle_torque * c.force_per_torque_max;
  c.constrained_min_actuator_force = c.singular_inside_workspace ? kInf : c.grid_max_actuator_force;
  c.neutral_actuator_force =
      r.ankle_torque *
      constrained_bounds(robot_state(g, Eigen::Vector2d::Zero())).force_per_torque_max;
  return c;
}

}  // namespace arcid
