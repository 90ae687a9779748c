// observability — reproduces the seed's pose-set study (sec. 4.3): the observability index O
// (O4 = σ_p²/σ₁, Nahvi & Hollerbach; with O1–O5 beside it) of the identification Jacobians of
// the plane fit (Step 1) and of the constrained centre fit (Step 2) over candidate pose sets of
// the inversion/eversion arc, and whether a larger O gives a more accurate axis (a Monte Carlo of
// the STJ axis error per pose set, σ = 0.4 mm). The seed found that many equally distributed
// points maximise O, and that only the plane fit's 4th singular value vanishes.
#include <chrono>
#include <cmath>

#include "arcid/experiments/kcr.hpp"
#include "arcid/experiments/output.hpp"
#include "arcid/fitters/observability.hpp"
#include "arcid/fitters/two_axis_identification.hpp"
#include "arcid/generators/ankle_protocol.hpp"
#include "experiments_list.hpp"
#include "identification_study.hpp"

namespace arcid::exp {
namespace {

struct PoseSet {
  const char* name;
  int count;
  Interval range;
  gen::Spacing spacing;
};

constexpr PoseSet kPoseSets[] = {
    {"equal_41_full", 41, {-20, 20}, gen::Spacing::uniform},
    {"equal_12_full", 12, {-20, 20}, gen::Spacing::uniform},
    {"equal_5_full", 5, {-20, 20}, gen::Spacing::uniform},
    {"clustered_ends_41", 41, {-20, 20}, gen::Spacing::clustered_ends},
    {"random_41_full", 41, {-20, 20}, gen::Spacing::random},
    {"partial_half_41", 41, {-20, 0}, gen::Spacing::uniform},
    {"partial_quarter_41", 41, {-20, -10}, gen::Spacing::uniform},
    {"center_41", 41, {-5, 5}, gen::Spacing::uniform},
};

gen::AnkleProtocolSpec protocol_for(const PoseSet& p) {
  gen::AnkleProtocolSpec spec = gen::AnkleProtocolSpec::simulated();
  spec.ie_count = p.count;
  spec.ie_range = p.range;
  spec.spacing = p.spacing;
  return spec;
}

void add_indices(CsvTable& t, const std::string& pose_set, const char* jacobian, int points,
                 const Observability& o) {
  t.add(pose_set).add(jacobian).add(points).add(o.rank).add(
      static_cast<int>(o.singular_values.size()));
  t.add(o.singular_values.size() > 0 ? o.singular_values[o.singular_values.size() - 1] : kNaN);
  t.add(o.condition_number).add(o.o1).add(o.o2).add(o.o3).add(o.o4).add(o.o5);
  t.end_row();
}

void run(const RunConfig& cfg, const MethodSet& /*methods*/, const std::filesystem::path& dir) {
  const auto start = std::chrono::steady_clock::now();
  const AnkleModel model;
  const double sigma = gen::kAnkleSigmaDigitizer;
  Study study;
  study.experiment = "observability";
  study.reproduces = "dissertation sec. 4.3 pose-set selection by the observability index";
  study.kcr_parameters = circle3_kcr_parameters();
  study.axis_metrics = true;
  study.methods = {"svd+geometric3d", "svd+projected:riemann"};
  for (const PoseSet& p : kPoseSets) study.scenarios.push_back({p.name, p.count, sigma, {}});
  study.options = {{"arc", "inversion/eversion arc of P8 about the STJ (UAJ at neutral)"},
                   {"sigma_mm", sigma},
                   {"jacobians",
                    "at the true plane/circle, unscaled: column scaling (eq. 8) "
                    "normalises each set by its own column norms, which would hide "
                    "the number of points; the same parameters keep unscaled "
                    "indices comparable across pose sets"}};
  const PlaneMethod* svd = find_plane_method("svd");
  const Circle3Method* methods[2] = {find_circle3_method("geometric3d"),
                                     find_circle3_method("projected:riemann")};
  const std::int64_t trials = trials_for(*find_experiment("observability"), cfg);
  const auto records =
      run_trials(study, trials, cfg, [&](int s, std::int64_t trial, std::span<TrialRecord> out) {
        gen::Engine engine = gen::trial_engine(cfg.seed, scenario_id(study.scenarios[s].name),
                                               static_cast<std::uint64_t>(trial));
        const gen::AnkleTrial t = gen::make_ankle_trial(model, protocol_for(kPoseSets[s]),
                                                        gen::NoiseModel::gaussian(sigma), engine);
        for (std::size_t m = 0; m < out.size(); ++m) {
          const AxisEstimate e = estimate_axis(t.ie.points, svd, methods[m]);
          TrialRecord& r = out[m];
          r.status = e.fit.summary.status;
          r.iterations = e.fit.summary.iterations;
          r.failed = !e.fit.summary.ok() || !e.axis.direction.allFinite();
          if (!r.failed) measure_axis_errors(e, t.ie, sigma, r);
        }
      });
  if (cfg.rank != 0) return;
  ObservabilityOptions unscaled;
  unscaled.column_scaling = false;
  CsvTable t({"pose_set", "jacobian", "points", "rank", "parameters", "smallest_singular_value",
              "condition_number", "o1", "o2", "o3", "o4", "o5"});
  for (const PoseSet& p : kPoseSets) {
    gen::Engine engine = gen::trial_engine(cfg.seed, scenario_id(p.name), 0);
    const gen::AnkleTrial exact =
        gen::make_ankle_trial(model, protocol_for(p), gen::NoiseModel::none(), engine);
    const Circle3& c = exact.ie.truth;
    const Plane3 plane{c.normal, c.normal.dot(c.center)};
    add_indices(t, p.name, "plane", p.count,
                analyze_jacobian(plane_jacobian(exact.ie.true_points, plane), unscaled));
    add_indices(t, p.name, "constrained_center", p.count,
                analyze_jacobian(constrained_center_jacobian(exact.ie.true_points, c), unscaled));
    add_indices(t, p.name, "circle3", p.count,
                analyze_jacobian(circle3_jacobian(exact.ie.true_points, c), unscaled));
  }
  write_file_atomic(dir / "observability.csv", t.text());
  write_study(study, records, trials, cfg, dir,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

}  // namespace

Experiment observability_experiment() {
  return {"observability",
          "dissertation sec. 4.3 pose-set selection by the observability index",
          "O1-O5 of the plane and centre Jacobians over pose sets, and the axis error they give",
          3000,
          30,
          &run};
}

}  // namespace arcid::exp
