// The options check the iterative 2D fits share (lm, chernov-lesort, landau, trust-region).
#pragma once

#include "arcid/core/status.hpp"

namespace arcid {

// max_iterations ≥ 1; gradient_tolerance finite and ≥ 0 (0: stop only when no step helps).
inline OptionsError validate_iteration_options(int max_iterations, double gradient_tolerance) {
  if (!valid_iteration_cap(max_iterations)) return "max_iterations must be at least 1";
  if (!finite_nonnegative(gradient_tolerance)) {
    return "gradient_tolerance must be finite and non-negative";
  }
  return std::nullopt;
}

}  // namespace arcid
