// Experiments: one file each (experiments/src/exp_<name>.cpp), listed in one explicit registry.
// An experiment runs its Monte Carlo study (or deterministic computation) and writes its outputs
// into a directory: trials.csv / summary.csv / manifest.json for studies, plus any tables its
// report needs. Reports read these files only.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

#include "arcid/experiments/runner.hpp"
#include "arcid/fitters/registry.hpp"

namespace arcid::exp {

struct Experiment {
  std::string_view name;
  std::string_view reproduces;  // the dissertation's table/figure, or what is new
  std::string_view description;
  std::int64_t default_trials;  // per scenario, sized for `arcid reproduce` (~10 min in all)
  std::int64_t quick_trials;    // for `arcid reproduce --quick` (~1 min in all)
  void (*run)(const RunConfig& cfg, const MethodSet& methods, const std::filesystem::path& dir);
};

std::span<const Experiment> experiments();
const Experiment* find_experiment(std::string_view name);

// Trials to run: cfg.trials if set, else the experiment's quick or default count.
std::int64_t trials_for(const Experiment& e, const RunConfig& cfg);

}  // namespace arcid::exp
