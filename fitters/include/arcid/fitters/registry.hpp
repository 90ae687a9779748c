// The method registry: one explicit, data-only list of every built-in method (no
// self-registering statics). Tests, benchmarks, experiments and the CLI iterate it, so a new
// method is one source file plus one line in registry.cpp.
//
// Users extend arcid without editing it: experiment runners and benchmarks take a
// std::span<const Circle2Method>, and the built-in list is only the default.
#pragma once

#include <span>
#include <string_view>

#include "arcid/fitters/circle2_fit.hpp"

namespace arcid {

enum class MethodFamily {
  algebraic,  // closed form (eigen/SVD/linear solve): no iterations
  geometric,  // minimises orthogonal distances by a local optimiser
  iterative,  // fixed-point or other iteration that is not a least-squares optimiser
};
std::string_view to_string(MethodFamily family);

// What a method promises under a similarity transform of its input. Tests check exactly the
// promised properties; Karimäki (origin at a data point) and Riemann (sphere scale) are not
// fully invariant.
struct Invariance {
  bool translation = true;
  bool rotation = true;
  bool scaling = true;
};

using Circle2FitFn = Circle2Fit (*)(Points2 points);

struct Circle2Method {
  std::string_view name;        // CLI and file name, e.g. "hyper"
  MethodFamily family;
  int min_points;               // fewer gives too_few_points
  std::string_view reference;   // paper and equation
  Circle2FitFn fit;             // runs the method with its default options
  Invariance invariance{};
  bool geometric_minimum = false;  // converges to the geometric (orthogonal LS) minimum
};

// Every built-in 2D circle fitter, in a fixed order.
std::span<const Circle2Method> circle2_methods();

// nullptr when no method has that name.
const Circle2Method* find_circle2_method(std::string_view name,
                                         std::span<const Circle2Method> methods = circle2_methods());

}  // namespace arcid
