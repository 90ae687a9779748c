// Internal: the descriptor of each experiment, defined in its own exp_<name>.cpp.
#pragma once

#include "arcid/experiments/experiment.hpp"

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

}  // namespace arcid::exp
