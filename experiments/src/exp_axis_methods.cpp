// axis-methods — new (the dissertation claims its arc method is "simple, accurate and robust"
// beside the marker-based methods it cites, but never measures them): every axis method on the
// same simulated subjects, trials and noise draws, under the errors of a real session
// (generators/ankle_session.hpp): range of motion, noise, leakage of the held joint, shank
// motion with and without proximal markers, soft-tissue artefact on skin markers, pose count.
//
// Methods. The arc pipelines fit the digitized point P8 (bone-referenced: no artefact):
// arc:svd+geometric3d, arc:svd+projected:riemann and the seed's nonlinear arc:lm+constrained.
// The point-based marker methods run on P8 alone (/P8, the same information as the arc method)
// and on the foot plate's markers (/plate); the pose-based ones (sara, att, mfha) on the plates.
// Single-axis methods identify the UAJ from the DP arc and the STJ from the IE arc; two-axis fits
// both from the combined circumduction. In cells with proximal_markers = 1 every method gets the
// shank plate and works in the shank's frame; otherwise the lab is taken as the shank frame.
//
// Metrics (per trial; summary.csv aggregates them): axis_angle_deg and axis_distance are the STJ
// direction error and the distance of the true joint point (the true axis' point nearest to P8
// at the motion's first pose) from the estimated axis; extras: the same for the UAJ, the D-H a
// and α errors (absolute, and signed: their mean is the bias, their sd the spread).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "arcid/core/lines.hpp"
#include "arcid/core/units.hpp"
#include "arcid/experiments/axis_methods.hpp"
#include "arcid/experiments/output.hpp"
#include "arcid/experiments/stats.hpp"
#include "arcid/experiments/study_trials.hpp"
#include "experiments_list.hpp"

namespace arcid::exp {
namespace {

struct CellSettings {
  double rom_deg = 40.0;
  double sigma = 0.4;
  double leakage_deg = 0.0;
  bool leakage_random = false;
  double shank_deg = 0.0;
  bool proximal = false;
  double sta_mm = 0.0;
  int n_poses = 20;
};

AxisMethodsCell make_cell(const CellSettings& c) {
  AxisMethodsCell cell;
  // Each arc sweeps rom_deg, up to its joint's range in the model (DP 70°, IE 40°).
  cell.motion.dp_rom_deg = std::min(c.rom_deg, 70.0);
  cell.motion.ie_rom_deg = std::min(c.rom_deg, 40.0);
  cell.motion.dp_poses = c.n_poses;
  cell.motion.ie_poses = c.n_poses;
  cell.motion.combined_poses = 2 * c.n_poses;
  cell.errors.noise = gen::NoiseModel::gaussian(c.sigma);
  cell.errors.leakage_deg = c.leakage_deg;
  cell.errors.leakage =
      c.leakage_random ? gen::ProtocolErrors::Leakage::random : gen::ProtocolErrors::Leakage::drift;
  // Shank motion: a rotation of shank_deg and a translation of 1 mm per degree.
  cell.errors.shank_rotation_deg = c.shank_deg;
  cell.errors.shank_translation_mm = c.shank_deg;
  cell.errors.sta_mm = c.sta_mm;
  cell.proximal = c.proximal;
  char name[160];
  std::snprintf(name, sizeof name, "rom%g_sigma%g_leak%g%s_shank%g%s_sta%g_n%d", c.rom_deg, c.sigma,
                c.leakage_deg, c.leakage_random ? "r" : "d", c.shank_deg, c.proximal ? "p" : "",
                c.sta_mm, c.n_poses);
  cell.scenario = {name,
                   3 * c.n_poses,
                   c.sigma,
                   {{"rom_deg", c.rom_deg},
                    {"sigma", c.sigma},
                    {"leakage_deg", c.leakage_deg},
                    {"leakage_random", c.leakage_random ? 1.0 : 0.0},
                    {"shank_motion_deg", c.shank_deg},
                    {"proximal_markers", c.proximal ? 1.0 : 0.0},
                    {"sta_mm", c.sta_mm},
                    {"n_poses", c.n_poses}}};
  return cell;
}

// The default grid: one factor at a time about a baseline (40° arcs, σ 0.4 mm, no protocol
// error, 20 poses per arc), sized for `arcid reproduce`. The full grid crosses every level.
}  // namespace

std::vector<AxisMethodsCell> axis_methods_cells(bool full) {
  const CellSettings base;
  std::vector<AxisMethodsCell> out;
  if (full) {
    for (double rom : {5.0, 10.0, 20.0, 40.0, 70.0})
      for (double sigma : {0.1, 0.4, 1.0})
        for (double leak : {0.0, 2.0, 5.0, 10.0})
          for (double shank : {0.0, 5.0, 10.0})
            for (bool proximal : {false, true})
              for (double sta : {0.0, 2.0, 5.0, 10.0})
                for (int n : {10, 20, 50}) {
                  CellSettings c;
                  c.rom_deg = rom;
                  c.sigma = sigma;
                  c.leakage_deg = leak;
                  c.shank_deg = shank;
                  c.proximal = proximal;
                  c.sta_mm = sta;
                  c.n_poses = n;
                  out.push_back(make_cell(c));
                }
    return out;
  }
  out.push_back(make_cell(base));
  const auto vary = [&](auto set, std::initializer_list<double> levels) {
    for (double v : levels) {
      CellSettings c = base;
      set(c, v);
      out.push_back(make_cell(c));
    }
  };
  vary([](CellSettings& c, double v) { c.rom_deg = v; }, {5.0, 10.0, 20.0, 70.0});
  vary([](CellSettings& c, double v) { c.sigma = v; }, {0.1, 1.0});
  vary([](CellSettings& c, double v) { c.leakage_deg = v; }, {2.0, 5.0, 10.0});
  vary(
      [](CellSettings& c, double v) {
        c.leakage_deg = v;
        c.leakage_random = true;
      },
      {5.0});
  for (bool proximal : {false, true}) {
    vary(
        [&](CellSettings& c, double v) {
          c.shank_deg = v;
          c.proximal = proximal;
        },
        {5.0, 10.0});
  }
  vary([](CellSettings& c, double v) { c.sta_mm = v; }, {2.0, 5.0, 10.0});
  vary([](CellSettings& c, double v) { c.n_poses = static_cast<int>(v); }, {10.0, 50.0});
  return out;
}

std::vector<AxisContender> axis_contenders() {
  std::vector<AxisContender> out;
  for (const char* arc : {"arc:svd+geometric3d", "arc:svd+projected:riemann", "arc:lm+constrained"})
    out.push_back({arc, find_axis_method(arc), AxisPoints::p8});
  for (const char* m : {"gl", "bcls", "geometric-axis"}) {
    out.push_back({std::string(m) + "/P8", find_axis_method(m), AxisPoints::p8});
    out.push_back({std::string(m) + "/plate", find_axis_method(m), AxisPoints::plate});
  }
  for (const char* m : {"sara", "att", "mfha", "two-axis"})
    out.push_back({m, find_axis_method(m), AxisPoints::plate});
  return out;
}

namespace {

MarkerTrajectories trajectories(const std::vector<Eigen::Matrix3Xd>& markers, char prefix) {
  const Eigen::Index n = markers.empty() ? 0 : markers.front().cols();
  std::vector<std::string> names;
  for (std::size_t m = 0; m < markers.size(); ++m) names.push_back(prefix + std::to_string(m + 1));
  std::vector<Eigen::Matrix3Xd> frames(static_cast<std::size_t>(n),
                                       Eigen::Matrix3Xd(3, markers.size()));
  for (Eigen::Index k = 0; k < n; ++k) {
    for (std::size_t m = 0; m < markers.size(); ++m) {
      frames[static_cast<std::size_t>(k)].col(static_cast<Eigen::Index>(m)) = markers[m].col(k);
    }
  }
  return make_marker_trajectories(std::move(names), frames, "mm");
}

MotionInput motion_input(const gen::MotionRecording& rec) {
  return {trajectories({rec.digitizer}, 'P'), trajectories(rec.foot_markers, 'F'),
          trajectories(rec.shank_markers, 'S'), rec.true_digitizer.col(0)};
}

AxisFit run(const AxisContender& c, const MotionInput& in, bool proximal) {
  AxisInput input;
  input.distal = c.points == AxisPoints::p8 ? &in.p8 : &in.plate;
  input.proximal = proximal ? &in.shank : nullptr;
  return c.method->fit(input);
}

Eigen::Vector3d nearest_on(const Axis3& axis, const Eigen::Vector3d& p) {
  const Eigen::Vector3d u = axis.direction.normalized();
  return axis.point + u * u.dot(p - axis.point);
}

// Extra metrics, in this order (see the study's extra_metrics).
enum Extra { uaj_angle, uaj_distance, a_error, alpha_error, a_signed, alpha_signed, n_extra };

double line_angle_deg(const CommonNormal& n) {
  return std::min(n.angle, std::numbers::pi - n.angle) * kDegreesPerRadian;
}

void measure(const Axis3& uaj, const Axis3& stj, bool ok, const AxisTruth& truth, TrialRecord& r) {
  r.failed = !ok || !uaj.direction.allFinite() || !uaj.point.allFinite() ||
             !stj.direction.allFinite() || !stj.point.allFinite();
  r.extra.assign(n_extra, TrialRecord::kNaNd);
  if (r.failed) return;
  r.axis_angle_deg = angle_between_lines(stj.direction, truth.stj.direction) * kDegreesPerRadian;
  r.axis_distance = distance_to_line(truth.stj_point, stj);
  r.extra[uaj_angle] = angle_between_lines(uaj.direction, truth.uaj.direction) * kDegreesPerRadian;
  r.extra[uaj_distance] = distance_to_line(truth.uaj_point, uaj);
  const CommonNormal est = common_normal(uaj, stj);
  r.extra[a_signed] = est.distance - truth.a;
  r.extra[alpha_signed] = line_angle_deg(est) - truth.alpha_deg;
  r.extra[a_error] = std::abs(r.extra[a_signed]);
  r.extra[alpha_error] = std::abs(r.extra[alpha_signed]);
}

AxisTruth truth_of(const Axis3& uaj, const Axis3& stj, const Eigen::Vector3d& uaj_marker,
                   const Eigen::Vector3d& stj_marker) {
  AxisTruth t{uaj, stj, nearest_on(uaj, uaj_marker), nearest_on(stj, stj_marker)};
  const CommonNormal n = common_normal(uaj, stj);
  t.a = n.distance;
  t.alpha_deg = line_angle_deg(n);
  return t;
}

}  // namespace

AxisMethodsTrial make_axis_methods_trial(const AxisMethodsCell& cell, std::uint64_t seed,
                                         std::int64_t trial) {
  gen::SessionEngines engines = gen::session_engines(seed, scenario_id(cell.scenario.name),
                                                     static_cast<std::uint64_t>(trial));
  AxisMethodsTrial d;
  d.session = gen::make_ankle_session(AnkleParameters::dul_johnson(), gen::SubjectSpec{},
                                      gen::ClusterSpec{}, cell.motion, cell.errors, engines);
  d.dp = motion_input(d.session.dp);
  d.ie = motion_input(d.session.ie);
  d.combined = motion_input(d.session.combined);
  d.isolated = truth_of(d.session.true_uaj, d.session.true_stj, d.dp.p8_first, d.ie.p8_first);
  // The combined motion's first pose is at θdp ≠ the IE arc's held angle: its STJ is there.
  const AnkleModel model(d.session.subject);
  d.circumduction = truth_of(d.session.true_uaj, model.stj(d.session.combined.dp_deg(0)),
                             d.combined.p8_first, d.combined.p8_first);
  return d;
}

void identify_axes(const AxisContender& c, const AxisMethodsTrial& d, bool proximal,
                   TrialRecord& r) {
  if (c.method->axes == 2) {
    const AxisFit fit = run(c, d.combined, proximal);
    r.status = fit.summary.status;
    r.iterations = fit.summary.iterations;
    const Axis3 second = fit.second ? fit.second->axis : Axis3{};
    measure(fit.axis, second, fit.summary.ok() && fit.second.has_value(), d.circumduction, r);
    return;
  }
  const AxisFit uaj = run(c, d.dp, proximal);
  const AxisFit stj = run(c, d.ie, proximal);
  r.status = !uaj.summary.ok() ? uaj.summary.status : stj.summary.status;
  r.iterations = uaj.summary.iterations + stj.summary.iterations;
  measure(uaj.axis, stj.axis, uaj.summary.ok() && stj.summary.ok(), d.isolated, r);
}

namespace {

// Median wall time of one identification (both axes) per method, on trial 0 of the first cell.
std::string timing_csv(const AxisMethodsCell& cell, const std::vector<AxisContender>& methods,
                       std::uint64_t seed, int repetitions) {
  CsvTable t({"scenario", "method", "median_us_per_identification"});
  const AxisMethodsTrial d = make_axis_methods_trial(cell, seed, 0);
  for (const AxisContender& c : methods) {
    std::vector<double> us;
    for (int k = 0; k < repetitions; ++k) {
      TrialRecord r;
      const auto start = std::chrono::steady_clock::now();
      identify_axes(c, d, cell.proximal, r);
      us.push_back(
          std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
              .count());
    }
    t.add(cell.scenario.name).add(c.label).add(describe(us).median);
    t.end_row();
  }
  return t.text();
}

}  // namespace

void run_axis_methods_trial(const AxisMethodsCell& cell, std::span<const AxisContender> contenders,
                            std::uint64_t seed, std::int64_t trial, std::span<TrialRecord> out) {
  const AxisMethodsTrial d = make_axis_methods_trial(cell, seed, trial);
  for (std::size_t m = 0; m < out.size(); ++m)
    identify_axes(contenders[m], d, cell.proximal, out[m]);
}

namespace {

void run_axis_methods(const RunConfig& cfg, const MethodSet&, const std::filesystem::path& dir) {
  const auto start = std::chrono::steady_clock::now();
  const Experiment& self = *find_experiment("axis-methods");
  const std::vector<AxisMethodsCell> grid = axis_methods_cells(cfg.full_grid);
  const std::vector<AxisContender> methods = axis_contenders();
  Study study;
  study.experiment = "axis-methods";
  study.reproduces = std::string(self.reproduces);
  study.kcr_parameters = {};
  study.axis_metrics = true;
  study.extra_metrics = {"uaj_angle_deg",   "uaj_distance",   "a_error",
                         "alpha_error_deg", "a_signed_error", "alpha_signed_error_deg"};
  for (const auto& c : grid) study.scenarios.push_back(c.scenario);
  for (const auto& m : methods) study.methods.push_back(m.label);
  study.options = {
      {"model",
       "Dul & Johnson-derived ankle model, right foot; subjects drawn with Isman & "
       "Inman's axis spreads (1 SD) and a 5 % foot-size spread"},
      {"markers",
       "P8 digitized (bone, no artefact); 4-marker plates of 60 mm on the foot "
       "dorsum and the anterior tibia"},
      {"grid", cfg.full_grid ? "full" : "default (one factor at a time about the baseline)"},
      {"baseline",
       "40° arcs (DP and IE), σ 0.4 mm, no leakage, still shank, no artefact, 20 "
       "poses per arc, 40 for the circumduction"},
      {"metrics",
       "axis_* = STJ, uaj_* = UAJ; distances of the true joint point (nearest P8 at "
       "the motion's first pose) from the estimated axis, mm; a, α: D-H row UAJ → STJ"}};
  const auto records = run_trials(study, trials_for(self, cfg), cfg,
                                  [&](int s, std::int64_t trial, std::span<TrialRecord> out) {
                                    run_axis_methods_trial(grid[static_cast<std::size_t>(s)],
                                                           methods, cfg.seed, trial, out);
                                  });
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (cfg.rank != 0) return;
  write_study(study, records, trials_for(self, cfg), cfg, dir, wall);
  write_file_atomic(dir / "timing.csv", timing_csv(grid.front(), methods, cfg.seed, 5));
}

}  // namespace

Experiment axis_methods_experiment() {
  return {"axis-methods",
          "new: the arc method against the marker-based axis methods under realistic errors",
          "every axis method on the same subjects and noise: ROM, σ, leakage, shank motion, "
          "soft-tissue artefact, pose count",
          // ~20 ms of CPU per trial (all methods; two-axis ~14 ms): 300 trials × 20 cells is
          // about a minute on 2 cores and brings the widest standard errors (the artefact and
          // shank-motion cells) down by √10 from the former 30
          300,
          2,
          &run_axis_methods};
}

}  // namespace arcid::exp
