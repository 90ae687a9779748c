// Fit status and summary shared by every arcid method.
//
// A FitSummary fails closed: until a fitter writes it, it says `not_run` and that no output was
// written. Messages are static strings (no allocation per fit), so a summary is cheap to copy.
#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <string_view>

namespace arcid {

enum class FitStatus {
  ok,                 // converged (or closed-form solution found); the output is valid
  max_iterations,     // iterative method hit its cap; the output is the last iterate
  too_few_points,     // fewer points than the method's minimum; no output
  non_finite_input,   // a NaN or infinite coordinate; no output
  degenerate_input,   // coincident or collinear points: no finite circle/plane; no output
  numerical_failure,  // breakdown inside the method (singular system, divergence); no output
  invalid_options,    // an options field is out of its documented range; no output, data unread
  not_run,            // the method was not called
};

std::string_view to_string(FitStatus status);
std::optional<FitStatus> fit_status_from_string(std::string_view text);

// What an options struct's validate() returns: nullopt when every field is in its documented
// range, else a static message naming the bad field.
using OptionsError = std::optional<std::string_view>;

// The checks the fitters' options share. NaN fails both (every comparison with NaN is false).
// The validate() of an iteration cap, the one check many options structs make.
inline OptionsError check_iteration_cap(int max_iterations) {
  if (max_iterations < 1) return "max_iterations must be at least 1";
  return std::nullopt;
}
inline bool finite_nonnegative(double x) {
  return x >= 0.0 && x <= std::numeric_limits<double>::max();
}
inline bool finite_positive(double x) { return x > 0.0 && x <= std::numeric_limits<double>::max(); }

struct FitSummary {
  FitStatus status = FitStatus::not_run;
  std::string_view message = "fit was not run";
  int iterations = 0;
  double final_cost = std::numeric_limits<double>::quiet_NaN();  // method's own objective
  // True when the output fields hold an estimate (ok or max_iterations). False outputs are NaN.
  bool output_written = false;

  [[nodiscard]] bool ok() const { return status == FitStatus::ok; }
};

// Summary for a failure: no output written.
inline FitSummary fit_failure(FitStatus status, std::string_view message, int iterations = 0) {
  FitSummary s;
  s.status = status;
  s.message = message;
  s.iterations = iterations;
  return s;
}

// Summary for a success (or a max_iterations result, which still carries an estimate).
inline FitSummary fit_success(std::string_view message, int iterations, double final_cost,
                              FitStatus status = FitStatus::ok) {
  FitSummary s;
  s.status = status;
  s.message = message;
  s.iterations = iterations;
  s.final_cost = final_cost;
  s.output_written = true;
  return s;
}

}  // namespace arcid
