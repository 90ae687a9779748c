#include "circle2_study.hpp"

#include <chrono>
#include <cmath>

#include "arcid/experiments/kcr.hpp"
#include "arcid/experiments/output.hpp"
#include "arcid/experiments/study_trials.hpp"

namespace arcid::exp {
namespace {

void measure(const Circle2Fit& fit, const gen::Arc2Trial& t, const Eigen::Matrix3d& kcr,
             TrialRecord& r) {
  r.status = fit.summary.status;
  r.iterations = fit.summary.iterations;
  const bool finite = fit.circle.center.allFinite() && std::isfinite(fit.circle.radius);
  // docs/methods.md §4.4: a fit that did not converge, is not finite, or is more than 10× too
  // large counts as a failure: an infinite error in the all-trial statistics.
  r.failed = !fit.summary.ok() || !finite || fit.circle.radius > 10.0 * t.truth.radius;
  if (!finite) return;
  const Eigen::Vector3d e(fit.circle.center.x() - t.truth.center.x(),
                          fit.circle.center.y() - t.truth.center.y(),
                          fit.circle.radius - t.truth.radius);
  r.center_error = e.head<2>().norm();
  r.radius_error = e[2];
  compare_with_kcr<3>(e, kcr, r);
}

// Median wall time of one fit, over `repetitions` runs on one fixed noisy arc per cell.
std::string timing_csv(const std::vector<Circle2Cell>& cells, const MethodSet& methods,
                       std::uint64_t seed, int repetitions) {
  CsvTable t({"scenario", "method", "n_points", "median_ns_per_fit", "ns_per_point"});
  for (const Circle2Cell& cell : cells) {
    gen::Engine engine = gen::trial_engine(seed, scenario_id(cell.scenario.name), 0);
    const gen::Arc2Trial trial = gen::make_arc2_trial(cell.arc, cell.noise, engine);
    for (const Circle2Method& m : methods.circle2) {
      std::vector<double> ns;
      ns.reserve(static_cast<std::size_t>(repetitions));
      for (int k = 0; k < repetitions; ++k) {
        const auto start = std::chrono::steady_clock::now();
        const Circle2Fit fit = m.fit(trial.points);
        const auto stop = std::chrono::steady_clock::now();
        volatile double sink = fit.circle.radius;  // keep the fit from being optimised away
        (void)sink;
        ns.push_back(std::chrono::duration<double, std::nano>(stop - start).count());
      }
      const double median = describe(ns).median;
      t.add(cell.scenario.name).add(m.name).add(cell.scenario.n_points).add(median);
      t.add(median / cell.scenario.n_points);
      t.end_row();
    }
  }
  return t.text();
}

// The bound per scenario, from the true points of trial 0 (with uniform spacing every trial has
// the same points): √(KCR_aa + KCR_bb) is the rms centre error and √KCR_RR the radius sd of an
// efficient estimator, and kcr_median_center the median centre error of a Gaussian efficient
// estimator (to set beside median errors), the reference lines of the error-vs-σ figures.
std::string kcr_csv(const std::vector<Circle2Cell>& cells, std::uint64_t seed) {
  CsvTable t({"scenario", "kcr_rms_center", "kcr_median_center", "kcr_sd_radius"});
  for (const Circle2Cell& cell : cells) {
    gen::Engine engine = gen::trial_engine(seed, scenario_id(cell.scenario.name), 0);
    const gen::Arc2Trial trial = gen::make_arc2_trial(cell.arc, cell.noise, engine);
    const Eigen::Matrix3d K = kcr_circle2(trial.truth, trial.true_points, cell.scenario.sigma);
    t.add(cell.scenario.name).add(std::sqrt(K(0, 0) + K(1, 1)));
    t.add(gaussian_norm_median(K.topLeftCorner<2, 2>())).add(std::sqrt(K(2, 2)));
    t.end_row();
  }
  return t.text();
}

}  // namespace

void run_circle2_trial(const Circle2Cell& cell, const MethodSet& methods, std::uint64_t seed,
                       std::int64_t trial, std::span<TrialRecord> out) {
  const gen::Arc2Trial t = draw_circle2_trial(cell, seed, trial);
  const Eigen::Matrix3d kcr = kcr_circle2(t.truth, t.true_points, cell.scenario.sigma);
  for (std::size_t m = 0; m < out.size(); ++m) {
    measure(methods.circle2[m].fit(t.points), t, kcr, out[m]);
  }
}

void run_circle2_study(const std::string& experiment, const std::string& reproduces,
                       const std::vector<Circle2Cell>& cells, const RunConfig& cfg,
                       const MethodSet& methods, std::int64_t trials,
                       const std::filesystem::path& dir, nlohmann::ordered_json options,
                       int timing_repetitions) {
  const auto start = std::chrono::steady_clock::now();
  Study study;
  study.experiment = experiment;
  study.reproduces = reproduces;
  study.options = std::move(options);
  for (const auto& c : cells) study.scenarios.push_back(c.scenario);
  for (const auto& m : methods.circle2) study.methods.emplace_back(m.name);
  const auto records =
      run_trials(study, trials, cfg, [&](int s, std::int64_t trial, std::span<TrialRecord> out) {
        run_circle2_trial(cells[static_cast<std::size_t>(s)], methods, cfg.seed, trial, out);
      });
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (cfg.rank != 0) return;
  write_file_atomic(dir / "kcr.csv", kcr_csv(cells, cfg.seed));
  write_study(study, records, trials, cfg, dir, wall);
  if (timing_repetitions > 0) {
    write_file_atomic(dir / "timing.csv", timing_csv(cells, methods, cfg.seed, timing_repetitions));
  }
}

}  // namespace arcid::exp
