// Internal: the list of every experiment, in the order `arcid reproduce` runs them and the report
// shows them. Adding an experiment is its file exp_<name>.cpp (built by the CMake glob), which
// defines `Experiment <name>_experiment()`, and one line here.
#pragma once

#include "arcid/experiments/experiment.hpp"

#define ARCID_EXPERIMENTS(X)     \
  X(fitter_comparison)           \
  X(noise_arc_sweep)             \
  X(identification_simulated)    \
  X(identification_experimental) \
  X(observability)               \
  X(ankle_workspace)             \
  X(robot_design)                \
  X(adversarial)

namespace arcid::exp {

#define ARCID_DECLARE_EXPERIMENT(name) Experiment name##_experiment();
ARCID_EXPERIMENTS(ARCID_DECLARE_EXPERIMENT)
#undef ARCID_DECLARE_EXPERIMENT

}  // namespace arcid::exp
