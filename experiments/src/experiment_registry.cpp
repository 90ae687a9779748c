#include <array>

#include "arcid/experiments/experiment.hpp"
#include "experiments_list.hpp"

namespace arcid::exp {
namespace {

// Every experiment of experiments_list.hpp, in its order.
#define ARCID_LIST_EXPERIMENT(name) name##_experiment(),
const std::array kExperiments{ARCID_EXPERIMENTS(ARCID_LIST_EXPERIMENT)};
#undef ARCID_LIST_EXPERIMENT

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
