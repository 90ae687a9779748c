// Internal: the descriptor of each experiment, defined in its own exp_<name>.cpp.
#pragma once

#include <vector>

#include "arcid/experiments/experiment.hpp"
#include "arcid/experiments/scenarios.hpp"

namespace arcid::exp {

Experiment fitter_comparison_experiment();
Experiment noise_arc_sweep_experiment();
Experiment ankle_workspace_experiment();
Experiment robot_design_experiment();
Experiment identification_simulated_experiment();
Experiment identification_experimental_experiment();
Experiment observability_experiment();
Experiment adversarial_experiment();
Experiment axis_methods_experiment();

// The scenarios of the 2D circle studies (scenarios.hpp hands them out by experiment name).
std::vector<Circle2Cell> fitter_comparison_cells();
std::vector<Circle2Cell> noise_arc_sweep_cells(bool quick);

}  // namespace arcid::exp
