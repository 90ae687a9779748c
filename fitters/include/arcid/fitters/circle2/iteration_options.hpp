// The options check and the option fields the iterative 2D fits share (lm, chernov-lesort,
// landau, trust-region).
#pragma once

#include "arcid/core/status.hpp"
#include "arcid/fitters/circle2_fit.hpp"

namespace arcid {

// max_iterations ≥ 1; gradient_tolerance finite and ≥ 0 (0: stop only when no step helps).
inline OptionsError validate_iteration_options(int max_iterations, double gradient_tolerance) {
  if (const OptionsError bad = check_iteration_cap(max_iterations)) return bad;
  if (!finite_nonnegative(gradient_tolerance)) {
    return "gradient_tolerance must be finite and non-negative";
  }
  return std::nullopt;
}

// The fields by name (core/named_options.hpp) of the start and the stopping rule these fits share.
template <typename Options, typename Visit>
void start_and_stopping_fields(Options& options, Visit& visit) {
  visit("start", options.start, kCircle2StartNames);
  visit("max_iterations", options.max_iterations);
  visit("gradient_tolerance", options.gradient_tolerance);
}

}  // namespace arcid
