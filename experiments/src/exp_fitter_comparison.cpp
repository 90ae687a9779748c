// fitter-comparison — reproduces the dissertation's 2D comparison of the nine circle fitters
// (sec. 4.3): a 60° arc with Gaussian noise σ = 0.06 on each coordinate; criteria the distance
// between estimated and true centre, the radius difference, and execution time.
//
// The seed gives neither the radius nor the number of points: we use R = 1 (so σ/R = 0.06) and
// N ∈ {20, 50, 100}, points evenly spaced including both ends (arc from 60° to 120°), and say so
// in the manifest. The seed concluded that the Riemann fit was the most accurate and fast; the
// report checks this against the median errors, the KCR-normalised q and the timings.

#include "circle2_study.hpp"
#include "experiments_list.hpp"

#include "arcid/core/units.hpp"

namespace arcid::exp {
namespace {

void run(const RunConfig& cfg, const MethodSet& methods, const std::filesystem::path& dir) {
  const std::vector<Circle2Cell> cells = fitter_comparison_cells();
  const nlohmann::ordered_json options = {
      {"radius", 1.0},
      {"arc_deg", 60.0},
      {"sigma", 0.06},
      {"n_points", {20, 50, 100}},
      {"spacing", "uniform, endpoints included, arc 60°..120°"},
      {"assumption", "the seed gives no radius or point count: R = 1 and N ∈ {20, 50, 100}"}};
  const Experiment& self = *find_experiment("fitter-comparison");
  run_circle2_study("fitter-comparison", std::string(self.reproduces), cells, cfg, methods,
                    trials_for(self, cfg), dir, options, cfg.quick ? 20 : 200);
}

}  // namespace

std::vector<Circle2Cell> fitter_comparison_cells() {
  std::vector<Circle2Cell> cells;
  for (const int n : {20, 50, 100}) {
    Circle2Cell c;
    c.scenario = {"arc60_n" + std::to_string(n), n, 0.06, {{"arc_deg", 60.0}, {"radius", 1.0}}};
    c.arc.circle = Circle2{{0.0, 0.0}, 1.0};
    c.arc.start = 60.0 * kRadiansPerDegree;
    c.arc.span = 60.0 * kRadiansPerDegree;
    c.arc.n = n;
    c.arc.spacing = gen::Spacing::uniform;
    c.noise = gen::NoiseModel::gaussian(0.06);
    cells.push_back(c);
  }
  return cells;
}

Experiment fitter_comparison_experiment() {
  return {"fitter-comparison",
          "dissertation sec. 4.3: comparison of the nine 2D circle fitters",
          "60° arc, σ = 0.06, R = 1, N ∈ {20, 50, 100}: centre distance, radius difference, time",
          5000,
          150,
          &run};
}

}  // namespace arcid::exp
