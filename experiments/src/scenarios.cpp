#include "arcid/experiments/scenarios.hpp"

#include "arcid/experiments/runner.hpp"
#include "experiments_list.hpp"
#include "identification_study.hpp"

namespace arcid::exp {

std::vector<Circle2Cell> circle2_cells(std::string_view experiment, bool quick) {
  if (experiment == "fitter-comparison") return fitter_comparison_cells();
  if (experiment == "noise-arc-sweep") return noise_arc_sweep_cells(quick);
  return {};
}

gen::Arc2Trial draw_circle2_trial(const Circle2Cell& cell, std::uint64_t seed, std::int64_t trial) {
  gen::Engine engine =
      gen::trial_engine(seed, scenario_id(cell.scenario.name), static_cast<std::uint64_t>(trial));
  return gen::make_arc2_trial(cell.arc, cell.noise, engine);
}

std::vector<AnkleCell> ankle_cells(std::string_view experiment) {
  if (experiment == "identification-simulated") {
    return identification_cells(gen::AnkleProtocolSpec::simulated());
  }
  if (experiment == "identification-experimental") {
    return identification_cells(gen::AnkleProtocolSpec::experimental());
  }
  return {};
}

gen::AnkleTrial draw_ankle_trial(const AnkleCell& cell, std::uint64_t seed, std::int64_t trial) {
  static const AnkleModel model;
  gen::Engine engine =
      gen::trial_engine(seed, scenario_id(cell.scenario.name), static_cast<std::uint64_t>(trial));
  return gen::make_ankle_trial(model, cell.protocol, gen::NoiseModel::gaussian(cell.sigma), engine);
}

}  // namespace arcid::exp
