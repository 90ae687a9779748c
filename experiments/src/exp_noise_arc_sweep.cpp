// noise-arc-sweep — new (the dissertation fixes one setting): accuracy of every 2D fitter
// relative to the KCR bound over noise level σ/R ∈ [1e-3, 1e-1] × arc span 10°..360° × N, to
// show the regime where each method breaks down. R = 1; N points evenly spaced (a full circle
// uses span 360°·(N−1)/N so the last point does not repeat the first).
#include <cmath>

#include "circle2_study.hpp"
#include "experiments_list.hpp"

#include "arcid/core/units.hpp"

namespace arcid::exp {
namespace {

const std::vector<double> kSigmas{1e-3, 3e-3, 1e-2, 3e-2, 1e-1};
const std::vector<double> kSpans{10, 30, 60, 120, 240, 360};

std::vector<int> point_counts(bool quick) {
  return quick ? std::vector<int>{20} : std::vector<int>{20, 100};
}

void run(const RunConfig& cfg, const MethodSet& methods, const std::filesystem::path& dir) {
  const std::vector<Circle2Cell> cells = noise_arc_sweep_cells(cfg.quick);
  const nlohmann::ordered_json options = {
      {"radius", 1.0},
      {"sigma_over_r", kSigmas},
      {"arc_deg", kSpans},
      {"n_points", point_counts(cfg.quick)},
      {"spacing", "uniform, endpoints included; full circle without the repeated endpoint"},
      {"breakdown_rule", "median q / 2.366 > 2 or failure rate > 5 %"}};
  const Experiment& self = *find_experiment("noise-arc-sweep");
  run_circle2_study("noise-arc-sweep", std::string(self.reproduces), cells, cfg, methods,
                    trials_for(self, cfg), dir, options);
}

}  // namespace

std::vector<Circle2Cell> noise_arc_sweep_cells(bool quick) {
  std::vector<Circle2Cell> cells;
  for (const int n : point_counts(quick)) {
    for (const double span : kSpans) {
      for (const double sigma : kSigmas) {
        Circle2Cell c;
        const double span_used = span == 360 ? 360.0 * (n - 1) / n : span;
        char name[64];
        std::snprintf(name, sizeof name, "n%d_arc%g_sigma%g", n, span, sigma);
        c.scenario = {name, n, sigma, {{"arc_deg", span}, {"sigma_over_r", sigma}}};
        c.arc.circle = Circle2{{0.0, 0.0}, 1.0};
        c.arc.start = -0.5 * span_used * kRadiansPerDegree;
        c.arc.span = span_used * kRadiansPerDegree;
        c.arc.n = n;
        c.arc.spacing = gen::Spacing::uniform;
        c.noise = gen::NoiseModel::gaussian(sigma);
        cells.push_back(c);
      }
    }
  }
  return cells;
}

Experiment noise_arc_sweep_experiment() {
  return {"noise-arc-sweep",
          "new: accuracy relative to KCR over σ/R × arc span × N",
          "σ/R 1e-3..1e-1 × arc 10°..360° × N ∈ {20, 100}, every 2D fitter",
          500,
          20,
          &run};
}

}  // namespace arcid::exp
