// Per-trial results of a Monte Carlo study and their aggregation per (scenario, method).
//
// Error conventions (all in the units of the experiment's points):
//   center_error   ‖ĉ − c‖ ≥ 0
//   radius_error   R̂ − R (signed: its mean is the radius bias)
//   q              eᵀ·KCR⁻¹·e with `q_dof` degrees of freedom (3 for 2D circles, 6 in space);
//                  an efficient unbiased Gaussian estimator has q ~ χ²_dof
//   axis_angle_deg angle between estimated and true axis as lines (modulo sign), degrees
//   axis_distance  distance of the true circle centre from the estimated axis line
// Experiments may add named extra metrics (e.g. D-H parameter errors).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "arcid/core/status.hpp"
#include "arcid/experiments/stats.hpp"

namespace arcid::exp {

// The most parameters a KCR bound of a study has (a circle in space: 6).
inline constexpr int kMaxKcrParameters = 6;
using KcrRatios = std::array<double, kMaxKcrParameters>;
inline constexpr KcrRatios kNaNKcrRatios = [] {
  KcrRatios a{};
  a.fill(std::numeric_limits<double>::quiet_NaN());
  return a;
}();

struct TrialRecord {
  int scenario = 0;  // index into the study's scenarios
  int method = 0;    // index into the study's methods
  std::int64_t trial = 0;
  FitStatus status = FitStatus::not_run;
  int iterations = 0;
  // A failure (docs/methods.md §4.4): status not ok, a non-finite estimate, or R̂ > 10 R. Failed
  // trials count in failure_rate and as an infinite error in the all-trial statistics
  // (SummaryRow).
  bool failed = true;
  double center_error = kNaNd;
  double radius_error = kNaNd;
  double q = kNaNd;
  double axis_angle_deg = kNaNd;
  double axis_distance = kNaNd;
  // Per KCR parameter k (the study's kcr_parameters order): e_k² / KCR_kk. Its mean over
  // trials is MSE_k / KCR_k, 1 for an efficient unbiased estimator. Unused entries stay NaN.
  KcrRatios kcr_ratio = kNaNKcrRatios;
  std::vector<double> extra;  // experiment-specific metrics, in the study's extra_metrics order

  static constexpr double kNaNd = std::numeric_limits<double>::quiet_NaN();
};

// Scenario descriptor: what the trials of one cell have in common.
struct Scenario {
  std::string name;  // unique within the study; also seeds the scenario's random streams
  int n_points = 0;
  double sigma = 0.0;
  std::vector<std::pair<std::string, double>> parameters;  // e.g. {"arc_deg", 60}
};

// One metric of a cell, two ways. `all`: over every trial, a failed trial counting as an
// infinite error, so a method that gives up on the hardest trials cannot look more accurate for
// it (its median is finite while fewer than half failed; its mean is infinite after one
// failure). `converged`: over the trials that did not fail only (conditional on success).
// A signed metric (radius_error) has no value for a failure, so its `all` statistics are NaN
// (undefined) whenever a trial failed, and equal `converged` otherwise.
struct MetricSummary {
  SampleStats all;
  SampleStats converged;
};

struct SummaryRow {
  int scenario = 0;
  int method = 0;
  int trials = 0;
  int failures = 0;
  double mean_iterations = 0.0;
  MetricSummary center_error, radius_error, abs_radius_error, q, axis_angle_deg, axis_distance;
  std::array<MetricSummary, kMaxKcrParameters> kcr_ratio;
  std::vector<MetricSummary> extra;  // error magnitudes (≥ 0), as the experiments define them
};

// Groups records by (scenario, method), in scenario-major order of first appearance.
std::vector<SummaryRow> summarize(const std::vector<TrialRecord>& records, int n_scenarios,
                                  int n_methods, std::size_t n_extra);

}  // namespace arcid::exp
