// Ceres settings shared by the joint-axis methods that minimise a least-squares cost (internal).
#pragma once

#include <ceres/ceres.h>

namespace arcid::detail {

// On normalized data (all quantities O(1)) a relative cost change of 1e-15 and a max-norm
// gradient and step of 1e-14 are at the rounding level of a sum of O(n) unit-size squares, so
// the minimum is located as well as doubles allow. Silent, one thread.
inline ceres::Solver::Options least_squares_options(ceres::LinearSolverType linear_solver,
                                                    int max_iterations) {
  ceres::Solver::Options options;
  options.linear_solver_type = linear_solver;
  options.max_num_iterations = max_iterations;
  options.function_tolerance = 1e-15;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-14;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;
  return options;
}

// Ceres counts the start as an iteration.
inline int iterations_of(const ceres::Solver::Summary& summary) {
  return std::max(0, static_cast<int>(summary.iterations.size()) - 1);
}

}  // namespace arcid::detail
