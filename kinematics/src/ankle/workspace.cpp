#include "arcid/kinematics/ankle/workspace.hpp"
#include "arcid/core/units.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

namespace arcid {
namespace {

// A vector-valued function on a box; each output's minimum and maximum are wanted.
using Objective = std::function<Eigen::Vector3d(const Eigen::VectorXd&)>;

struct Box {
  Eigen::VectorXd lo, hi;
  Eigen::VectorXi levels;  // sample count per variable (≥ 2, endpoints included)
};

// Bounded compass search (Kolda, Lewis & Torczon 2003): poll ±step on each variable, move to the
// first improvement, halve the steps when none improves. Derivative-free and monotone, so it
// can only improve on the sample it starts from; the box is respected by clamping.
void compass_search(const Objective& f, int output, double sense, const Box& box, double tolerance,
                    Eigen::VectorXd& x, double& best) {
  Eigen::VectorXd step =
      (box.hi - box.lo).cwiseQuotient((box.levels.array() - 1).cast<double>().matrix()) / 2;
  // Each halving shrinks the steps by 2 and a poll costs 2·dim evaluations: this cap is far above
  // what convergence to `tolerance` needs and only guards against cycling on a flat plateau.
  constexpr int kMaxPolls = 5000;
  for (int poll = 0; poll < kMaxPolls && step.maxCoeff() > tolerance; ++poll) {
    bool improved = false;
    for (Eigen::Index d = 0; d < x.size() && !improved; ++d) {
      for (double dir : {1.0, -1.0}) {
        Eigen::VectorXd trial = x;
        trial(d) = std::clamp(x(d) + dir * step(d), box.lo(d), box.hi(d));
        const double value = sense * f(trial)(output);
        if (value < best) {
          best = value;
          x = trial;
          improved = true;
          break;
        }
      }
    }
    if (!improved) step /= 2;
  }
}

// Minimum and maximum of each of the three outputs over the box.
std::array<Interval, 3> box_extremes(const Objective& f, const Box& box, bool refine,
                                     double tolerance) {
  const Eigen::Index dim = box.lo.size();
  std::array<double, 3> lo_value, hi_value;
  lo_value.fill(std::numeric_limits<double>::infinity());
  hi_value.fill(-std::numeric_limits<double>::infinity());
  std::array<Eigen::VectorXd, 3> lo_arg, hi_arg;
  Eigen::VectorXi index = Eigen::VectorXi::Zero(dim);
  Eigen::VectorXd x(dim);
  for (bool done = false; !done;) {
    for (Eigen::Index d = 0; d < dim; ++d) {
      x(d) = box.lo(d) + (box.hi(d) - box.lo(d)) * index(d) / (box.levels(d) - 1);
    }
    const Eigen::Vector3d v = f(x);
    for (int k = 0; k < 3; ++k) {
      if (v(k) < lo_value[k]) {
        lo_value[k] = v(k);
        lo_arg[k] = x;
      }
      if (v(k) > hi_value[k]) {
        hi_value[k] = v(k);
        hi_arg[k] = x;
      }
    }
    // Mixed-radix counter over the grid.
    Eigen::Index d = 0;
    for (; d < dim; ++d) {
      if (++index(d) < box.levels(d)) break;
      index(d) = 0;
    }
    done = d == dim;
  }
  std::array<Interval, 3> out;
  for (int k = 0; k < 3; ++k) {
    if (refine) {
      double best_lo = lo_value[k], best_hi = -hi_value[k];
      compass_search(f, k, 1.0, box, tolerance, lo_arg[k], best_lo);
      compass_search(f, k, -1.0, box, tolerance, hi_arg[k], best_hi);
      lo_value[k] = best_lo;
      hi_value[k] = -best_hi;
    }
    out[k] = Interval{lo_value[k], hi_value[k]};
  }
  return out;
}

int levels(double range, double step) {
  return std::max(2, static_cast<int>(std::ceil(range / step - 1e-9)) + 1);
}

Box input_box(const AnkleParameters& p, double step) {
  Box box;
  box.lo = Eigen::Vector2d(p.dp_range.lo, p.ie_range.lo);
  box.hi = Eigen::Vector2d(p.dp_range.hi, p.ie_range.hi);
  box.levels.resize(2);
  box.levels << levels(p.dp_range.hi - p.dp_range.lo, step),
      levels(p.ie_range.hi - p.ie_range.lo, step);
  return box;
}

PositionRanges position_ranges(const std::array<Interval, 3>& r) { return {r[0], r[1], r[2]}; }

}  // namespace

Eigen::Vector3d table_coordinates(const Eigen::Vector3d& d) { return {-d.y(), d.z(), -d.x()}; }

AnkleUncertainty AnkleUncertainty::isman_inman(double k) {
  return AnkleUncertainty{4.0 * k, 7.0 * k, 9.0 * k, 11.0 * k};
}

AnkleParameters perturb_axes(const AnkleParameters& nominal, const std::array<double, 4>& offsets) {
  AnkleParameters p = nominal;
  const Eigen::Vector3d u = nominal.uaj_direction.normalized();
  const double t = std::asin(std::clamp(u.x(), -1.0, 1.0)) + offsets[0] * kRadiansPerDegree;
  const double phi = std::atan2(u.y(), -u.z()) + offsets[1] * kRadiansPerDegree;
  p.uaj_direction =
      Eigen::Vector3d(std::sin(t), std::cos(t) * std::sin(phi), -std::cos(t) * std::cos(phi));
  const Eigen::Vector3d v = nominal.stj_direction.normalized();
  const double e = std::asin(std::clamp(v.x(), -1.0, 1.0)) + offsets[2] * kRadiansPerDegree;
  const double psi = std::atan2(v.z(), v.y()) + offsets[3] * kRadiansPerDegree;
  p.stj_direction =
      Eigen::Vector3d(std::sin(e), std::cos(e) * std::cos(psi), std::cos(e) * std::sin(psi));
  return p;
}

PositionRanges pf_position_ranges(const AnkleModel& model, const WorkspaceOptions& options) {
  const Eigen::Vector3d standing = model.p_f({});
  const Objective f = [&](const Eigen::VectorXd& x) {
    return table_coordinates(model.p_f({x(0), x(1)}) - standing);
  };
  return position_ranges(box_extremes(f, input_box(model.parameters(), options.input_step_deg),
                                      options.refine, options.refine_tolerance_deg));
}

OrientationRanges foot_orientation_ranges(const AnkleModel& model,
                                          const WorkspaceOptions& options) {
  const Objective f = [&](const Eigen::VectorXd& x) {
    const RollPitchYaw r = model.foot_rpy_deg({x(0), x(1)});
    return Eigen::Vector3d(r.roll, r.pitch, r.yaw);
  };
  const std::array<Interval, 3> r =
      box_extremes(f, input_box(model.parameters(), options.input_step_deg), options.refine,
                   options.refine_tolerance_deg);
  return OrientationRanges{r[0], r[1], r[2]};
}

PositionRanges extended_pf_position_ranges(const AnkleParameters& nominal,
                                           const WorkspaceOptions& options) {
  const Box inputs = input_box(nominal, options.uncertain_input_step_deg);
  const AnkleUncertainty& u = options.uncertainty;
  const Eigen::Vector4d half(u.uaj_tilt, u.uaj_rotation, u.stj_elevation, u.stj_deviation);
  Box box;
  box.lo.resize(6);
  box.hi.resize(6);
  box.levels.resize(6);
  box.lo << inputs.lo, -half;
  box.hi << inputs.hi, half;
  box.levels << inputs.levels, Eigen::Vector4i::Constant(std::max(2, options.uncertainty_levels));
  // P_f at standing does not depend on the axes (it is the zero pose), so every perturbed model
  // is measured from the same point.
  const Eigen::Vector3d standing = AnkleModel(nominal).p_f({});
  const Objective f = [&](const Eigen::VectorXd& x) {
    const AnkleModel model(perturb_axes(nominal, {x(2), x(3), x(4), x(5)}));
    return table_coordinates(model.p_f({x(0), x(1)}) - standing);
  };
  return position_ranges(box_extremes(f, box, options.refine, options.refine_tolerance_deg));
}

AnkleWorkspace compute_ankle_workspace(const AnkleParameters& nominal,
                                       const WorkspaceOptions& options) {
  const AnkleModel model(nominal);
  AnkleWorkspace w;
  w.table1 = pf_position_ranges(model, options);
  w.table2 = foot_orientation_ranges(model, options);
  w.table3 = extended_pf_position_ranges(nominal, options);
  w.knee_uaj_deg = model.knee_uaj_angle_deg();
  w.uaj_stj_deg = model.uaj_stj_angle_deg();
  return w;
}

AnkleWorkspace seed_ankle_workspace() {
  AnkleWorkspace w;
  w.table1 = PositionRanges{{-33.5, 22.4}, {-19.6, 22.0}, {-2.8, 14.4}};
  w.table2 = OrientationRanges{{-20.71, 9.84}, {-39.95, 36.63}, {-25.34, 37.15}};
  w.table3 = PositionRanges{{-67.6, 46.9}, {-4.55, 53.4}, {-7.6, 29.7}};
  w.knee_uaj_deg = 38.23;
  w.uaj_stj_deg = 60.21;
  return w;
}

}  // namespace arcid
