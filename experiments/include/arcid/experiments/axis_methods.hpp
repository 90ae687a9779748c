// The pieces of the axis-methods experiment (experiments/src/exp_axis_methods.cpp), public so
// that tests and bindings can check that every method sees the same trial: its cells, the
// methods it compares, one trial's data and one method's identification of both axes.
//
// Units: millimetres and degrees; every axis in the lab frame of the motion's first pose (the
// shank frame there). docs/experiments.md §2.10 describes the experiment.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "arcid/core/markers.hpp"
#include "arcid/experiments/records.hpp"
#include "arcid/fitters/axis_method.hpp"
#include "arcid/generators/ankle_session.hpp"

namespace arcid::exp {

// One cell: its label and parameters (summary.csv columns rom_deg, sigma, leakage_deg,
// leakage_random, shank_motion_deg, proximal_markers, sta_mm, n_poses) and the session it draws.
struct AxisMethodsCell {
  Scenario scenario;
  gen::SessionMotion motion;
  gen::ProtocolErrors errors;
  bool proximal = false;  // every method gets the shank plate and works in the shank's frame
};

// The default grid (one factor at a time about the baseline: 40° arcs, σ 0.4 mm, no protocol
// error, 20 poses per arc), or the full grid crossing every level.
std::vector<AxisMethodsCell> axis_methods_cells(bool full_grid);

// What a method is given: the digitized point P8 (bone-referenced) or the foot plate's markers.
enum class AxisPoints { p8, plate };

struct AxisContender {
  std::string label;  // summary.csv method name, e.g. "arc:svd+geometric3d", "gl/P8", "sara"
  const AxisMethod* method;
  AxisPoints points;
};

// The arc pipelines, gl/bcls/geometric-axis on P8 and on the plate, sara, att, mfha, two-axis.
std::vector<AxisContender> axis_contenders();

// One motion as every method sees it.
struct MotionInput {
  MarkerTrajectories p8, plate, shank;
  Eigen::Vector3d p8_first;  // true P8 at the first pose: fixes the true joint point
};

// The truth a method is measured against: both axes, their joint points (the true axis' point
// nearest to P8 at the motion's first pose) and the D-H a and α (degrees) between them.
struct AxisTruth {
  Axis3 uaj, stj;
  Eigen::Vector3d uaj_point, stj_point;
  double a = kNaN, alpha_deg = kNaN;
};

struct AxisMethodsTrial {
  gen::AnkleSession session;
  MotionInput dp, ie, combined;
  AxisTruth isolated;       // single-axis methods: UAJ from the DP arc, STJ from the IE arc
  AxisTruth circumduction;  // two-axis: both at the combined motion's first pose
};

// The trial `trial` of a cell (random streams from gen::session_engines).
AxisMethodsTrial make_axis_methods_trial(const AxisMethodsCell& cell, std::uint64_t seed,
                                         std::int64_t trial);

// Both axes by one method, measured into `r` (status, iterations, failure, STJ axis metrics and
// the extras uaj_angle_deg, uaj_distance, a_error, alpha_error_deg, a_signed_error,
// alpha_signed_error_deg).
void identify_axes(const AxisContender& c, const AxisMethodsTrial& d, bool proximal,
                   TrialRecord& r);

}  // namespace arcid::exp
