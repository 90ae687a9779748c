#include <array>

#include "arcid/experiments/experiment.hpp"
#include "experiments_list.hpp"

namespace arcid::exp {
namespace {

// Every experiment, in the order `arcid reproduce` runs them and the report shows them.
const std::array kExperiments{
    fitter_comparison_experiment(),
    noise_arc_sweep_experiment(),
    identification_simulated_experiment(),
    identification_experimental_experiment(),
    observability_experiment(),
    axis_methods_experiment(),
    ankle_workspace_experiment(),
    robot_design_experiment(),
    adversarial_experiment(),
};

}  // namespace

std::span<const Experiment> experiments() { return kExperiments; }

const Experiment* find_experiment(std::string_view name) {
  for (const auto& e : kExperiments) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

std::int64_t trials_for(const Experiment& e, const RunConfig& cfg) {
  if (cfg.trials > 0) return cfg.trials;
  return cfg.quick ? e.quick_trials : e.default_trials;
}

}  // namespace arcid::exp
