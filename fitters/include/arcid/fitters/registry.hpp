// The method registry: one explicit, data-only list of every built-in method (no
// self-registering statics). Tests, benchmarks, experiments and the CLI iterate it, so a new
// method is one source file plus one line in registry.cpp.
//
// Users extend arcid without editing it: experiment runners and benchmarks take a
// std::span<const Circle2Method>, and the built-in list is only the default.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "arcid/fitters/circle2_fit.hpp"
#include "arcid/fitters/circle3_fit.hpp"
#include "arcid/fitters/plane_fit.hpp"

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

struct Circle2Method {
  std::string_view name;  // CLI and file name, e.g. "hyper"
  MethodFamily family;
  int min_points;              // fewer gives too_few_points
  std::string_view reference;  // paper and equation
  Circle2FitFn fit;            // runs the method with its default options
  Invariance invariance{};
  bool geometric_minimum = false;  // converges to the geometric (orthogonal LS) minimum
};

// Every built-in 2D circle fitter, in a fixed order.
std::span<const Circle2Method> circle2_methods();

// nullptr when no method has that name.
const Circle2Method* find_circle2_method(
    std::string_view name, std::span<const Circle2Method> methods = circle2_methods());

// --- 3D plane and circle fitters ---------------------------------------------------------

struct PlaneMethod {
  std::string_view name;  // "svd", "lm", "tsvd-gn"
  MethodFamily family;
  int min_points;
  std::string_view reference;
  PlaneFitFn fit;  // runs the method with its default options
};

// A 3D circle method runs a plane fit, then its circle step. `circle2` is the 2D fitter of a
// projected:<name> method (nullptr for the others).
using Circle3FitFn = Circle3Fit (*)(Points3 points, PlaneFitFn plane_fit,
                                    const Circle2Method* circle2);

struct Circle3Method {
  std::string name;  // "constrained", "projected:<2d-name>", "geometric3d"
  MethodFamily family;
  int min_points;
  std::string reference;
  Circle3FitFn fit_fn;
  const Circle2Method* circle2 = nullptr;

  // Fits with the given plane method (default options of both steps).
  Circle3Fit fit(Points3 points, const PlaneMethod& plane) const {
    return fit_fn(points, plane.fit, circle2);
  }
};

// Every built-in plane fitter, in a fixed order.
std::span<const PlaneMethod> plane_methods();
const PlaneMethod* find_plane_method(std::string_view name,
                                     std::span<const PlaneMethod> methods = plane_methods());

// constrained, projected:<m> for every m in `circle2` (in its order), geometric3d. A project
// with its own 2D fitters gets their projected:<name> variants from this. The Circle3Method
// entries point into `circle2`, which must outlive them.
std::vector<Circle3Method> make_circle3_methods(std::span<const Circle2Method> circle2);

// make_circle3_methods(circle2_methods()), built once.
std::span<const Circle3Method> circle3_methods();
const Circle3Method* find_circle3_method(
    std::string_view name, std::span<const Circle3Method> methods = circle3_methods());

}  // namespace arcid
