// Internal: the list of every experiment, in the order `arcid reproduce` runs them and the report
// shows them. Adding an experiment is its file exp_<name>.cpp (built by the CMake glob), which
// defines `Experiment <name>_experiment()`, and one line here.
#pragma once

#include <vector>

#include "arcid/experiments/experiment.hpp"
#include "arcid/experiments/scenarios.hpp"

#define ARCID_EXPERIMENTS(X)     \
  X(fitter_comparison)           \
  X(noise_arc_sweep)             \
  X(identification_simulated)    \
  X(identification_experimental) \
  X(observability)               \
  X(axis_methods)                \
  X(ankle_workspace)             \
  X(robot_design)                \
  X(adversarial)

namespace arcid::exp {

#define ARCID_DECLARE_EXPERIMENT(name) Experiment name##_experiment();
ARCID_EXPERIMENTS(ARCID_DECLARE_EXPERIMENT)
#undef ARCID_DECLARE_EXPERIMENT

// The scenarios of the 2D circle studies (scenarios.hpp hands them out by experiment name).
std::vector<Circle2Cell> fitter_comparison_cells();
std::vector<Circle2Cell> noise_arc_sweep_cells(bool quick);

}  // namespace arcid::exp
