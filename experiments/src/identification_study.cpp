#include "identification_study.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include "arcid/core/units.hpp"
#include "arcid/experiments/kcr.hpp"
#include "arcid/experiments/study_trials.hpp"
#include "arcid/fitters/registry.hpp"
#include "arcid/fitters/two_axis_identification.hpp"

namespace arcid::exp {
namespace {

// One identification pipeline: a plane method and a circle method (docs/conventions.md §5.1).
struct Pipeline {
  std::string label;
  const PlaneMethod* plane;
  const Circle3Method* circle;
};

}  // namespace

// The pipelines of one study. It owns its 3D circle methods, which point into the study's
// MethodSet::circle2; `list` points into `circle3`, so the object is not copied or moved.
struct IdentificationTrials::Pipelines {
  std::vector<Circle3Method> circle3;
  std::vector<Pipeline> list;

  // From the methods' metadata: the seed's linear method (closed-form plane + every projected 2D
  // fit), its nonlinear method (every iterative plane + each 3D circle fit that is neither
  // projected nor a geometric minimum: the constrained sphere), and the orthogonal-distance
  // reference (closed-form plane + each geometric-minimum 3D fit).
  explicit Pipelines(const MethodSet& methods) : circle3(methods.circle3()) {
    const auto add = [&](bool closed_form_plane, auto&& takes) {
      for (const PlaneMethod& p : methods.plane) {
        if ((p.family == MethodFamily::algebraic) != closed_form_plane) continue;
        for (const Circle3Method& c : circle3) {
          if (takes(c)) list.push_back({std::string(p.name) + "+" + c.name, &p, &c});
        }
      }
    };
    const auto projected = [](const Circle3Method& c) { return c.circle2 != nullptr; };
    const auto spatial = [](const Circle3Method& c) { return c.circle2 == nullptr; };
    add(true, projected);
    add(false, [&](const Circle3Method& c) { return spatial(c) && !c.geometric_minimum; });
    add(true, [&](const Circle3Method& c) { return spatial(c) && c.geometric_minimum; });
  }
  Pipelines(const Pipelines&) = delete;
  Pipelines& operator=(const Pipelines&) = delete;
};

namespace {

// Extra metrics, in this order (see the study's extra_metrics).
enum Extra { uaj_angle, uaj_distance, a_error, uaj_stj_angle_error, n_extra };

void measure(const TwoAxisIdentification& id, const gen::AnkleTrial& t, double sigma,
             TrialRecord& r) {
  r.status = id.summary.status;
  r.iterations = id.uaj.fit.summary.iterations + id.stj.fit.summary.iterations;
  r.failed =
      !id.summary.ok() || !id.stj.axis.direction.allFinite() || !id.uaj.axis.direction.allFinite();
  r.extra.assign(n_extra, TrialRecord::kNaNd);
  if (r.failed) return;
  measure_axis_errors(id.stj, t.ie, sigma, r);
  r.extra[uaj_angle] =
      angle_between_lines(id.uaj.axis.direction, t.true_uaj.direction) * kDegreesPerRadian;
  r.extra[uaj_distance] = distance_to_line(t.dp.truth.center, id.uaj.axis);
  r.extra[a_error] = std::abs(id.distance - std::abs(t.true_uaj_to_stj.a));
  const double angle_as_lines = std::min(id.angle, std::numbers::pi - id.angle) * kDegreesPerRadian;
  r.extra[uaj_stj_angle_error] = std::abs(angle_as_lines - t.true_uaj_stj_angle_deg);
}

}  // namespace

IdentificationTrials::IdentificationTrials(const MethodSet& methods)
    : pipelines_(std::make_unique<const Pipelines>(methods)) {}

IdentificationTrials::~IdentificationTrials() = default;

std::vector<std::string> IdentificationTrials::labels() const {
  std::vector<std::string> out;
  for (const Pipeline& p : pipelines_->list) out.push_back(p.label);
  return out;
}

void IdentificationTrials::run(const AnkleCell& cell, std::uint64_t seed, std::int64_t trial,
                               std::span<TrialRecord> out) const {
  const gen::AnkleTrial t = draw_ankle_trial(cell, seed, trial);
  for (std::size_t m = 0; m < out.size(); ++m) {
    TwoAxisOptions options;
    options.plane = pipelines_->list[m].plane;
    options.circle = pipelines_->list[m].circle;
    measure(identify_two_axes(t.dp.points, t.ie.points, options), t, cell.sigma, out[m]);
  }
}

std::vector<AnkleCell> identification_cells(const gen::AnkleProtocolSpec& protocol) {
  std::vector<AnkleCell> cells;
  for (const double sigma : {gen::kAnkleSigmaModelUnits, gen::kAnkleSigmaDigitizer}) {
    char name[64];
    std::snprintf(name, sizeof name, "sigma%g_mm", sigma);
    cells.push_back({{name,
                      protocol.dp_count + protocol.ie_count,
                      sigma,
                      {{"dp_points", protocol.dp_count}, {"ie_points", protocol.ie_count}}},
                     protocol,
                     sigma});
  }
  return cells;
}

void measure_axis_errors(const AxisEstimate& estimate, const gen::Arc3Trial& arc, double sigma,
                         TrialRecord& r) {
  const Circle3& est = estimate.fit.circle;
  r.center_error = (est.center - arc.truth.center).norm();
  r.radius_error = est.radius - arc.truth.radius;
  compare_with_kcr<6>(circle3_error(arc.truth, est), kcr_circle3(arc.truth, arc.true_points, sigma),
                      r);
  r.axis_angle_deg =
      angle_between_lines(estimate.axis.direction, arc.true_axis.direction) * kDegreesPerRadian;
  r.axis_distance = distance_to_line(arc.truth.center, estimate.axis);
}

void run_identification_study(const std::string& experiment, const std::string& reproduces,
                              const gen::AnkleProtocolSpec& protocol, const RunConfig& cfg,
                              const MethodSet& methods, std::int64_t trials,
                              const std::filesystem::path& dir) {
  const auto start = std::chrono::steady_clock::now();
  const IdentificationTrials pipelines(methods);
  Study study;
  study.experiment = experiment;
  study.reproduces = reproduces;
  study.kcr_parameters = circle3_kcr_parameters();
  study.axis_metrics = true;
  study.extra_metrics = {"uaj_angle_deg", "uaj_distance", "a_error", "uaj_stj_angle_error_deg"};
  const std::vector<AnkleCell> cells = identification_cells(protocol);
  std::vector<double> sigmas;
  for (const AnkleCell& c : cells) {
    study.scenarios.push_back(c.scenario);
    sigmas.push_back(c.sigma);
  }
  study.methods = pipelines.labels();
  study.options = {
      {"model", "Dul & Johnson-derived ankle model (docs/kinematics.md §1.2-1.4), right foot"},
      {"marker", "P8 = P_f + (0, -140, 0) mm in foot coordinates [ASSUMP]"},
      {"protocol",
       {{"dp_points", protocol.dp_count},
        {"dp_range_deg", {protocol.dp_range.lo, protocol.dp_range.hi}},
        {"ie_points", protocol.ie_count},
        {"ie_range_deg", {protocol.ie_range.lo, protocol.ie_range.hi}}}},
      {"sigma_mm", sigmas},
      {"sigma_note", "0.04: the seed's σ in model units (mm); 0.4 mm: a digitizer-realistic σ"},
      {"metrics",
       "axis_* and center/radius/q refer to the STJ (IE arc); uaj_* to the UAJ; "
       "a_error = |common normal length − model a|; q has 6 dof (circle in space)"}};
  const auto records =
      run_trials(study, trials, cfg, [&](int s, std::int64_t trial, std::span<TrialRecord> out) {
        pipelines.run(cells[static_cast<std::size_t>(s)], cfg.seed, trial, out);
      });
  write_study(study, records, trials, cfg, dir,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace arcid::exp
