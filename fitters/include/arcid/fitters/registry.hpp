// The method registry: one explicit, data-only list of every built-in method (no
// self-registering statics). Tests, benchmarks, experiments and the CLI iterate it, so a new
// method is one source file plus one line in registry.cpp.
//
// Users extend arcid without editing it: experiments and benchmarks take a MethodSet, whose
// built-in lists are only the default.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "arcid/core/named_options.hpp"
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

// A method's fit with options given by name (core/named_options.hpp), or why they cannot be set.
template <typename FitFn>
struct ConfiguredFit {
  FitFn fit;                        // empty when `error` is set
  std::vector<OptionField> fields;  // every option the method takes, with the values it runs with
  std::optional<NamedOptionsError> error;
};

// A descriptor's `with_options`: its method with these options set on top of the entry's own
// (a variant's start from the variant's). A built-in method without settable fields has one that
// lists none; a project's descriptor may leave it empty, and then takes no options by name.
template <typename FitFn>
using WithOptionsFn = std::function<ConfiguredFit<FitFn>(std::span<const NamedOption> given)>;

// The descriptor of a method, the same for the three kinds (Circle2Method, PlaneMethod,
// Circle3Method). `fit` is any callable, stateless or not (a function, a closure over options or
// data, a binding's callable); calling it through the descriptor costs one indirect call, which
// the benchmarks measure (circle2_call/...). Named variants of a method with other options are
// entries of their own, "<method>:<variant>" (e.g. "landau:accelerated"), so every loop over a
// list tests, benchmarks and reports them too. Code decides behaviour from these fields, never
// from a name.
struct Circle2Method {
  std::string_view name;  // CLI and file name, e.g. "hyper", "lm:kasa-start"
  MethodFamily family;
  int min_points;              // fewer gives too_few_points
  std::string_view reference;  // paper and equation
  Circle2FitFn fit;            // runs the method with its options
  Invariance invariance{};
  bool geometric_minimum = false;  // converges to the geometric (orthogonal LS) minimum
  WithOptionsFn<Circle2FitFn> with_options = nullptr;
};

// Every built-in 2D circle fitter and its named variants, in a fixed order.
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
  PlaneFitFn fit;  // runs the method with its options
  Invariance invariance{};
  bool geometric_minimum = false;  // minimises Σ d_i² (orthogonal distances)
  WithOptionsFn<PlaneFitFn> with_options = nullptr;
};

// A 3D circle method runs a plane fit (the given PlaneFitFn), then its circle step.
using Circle3FitFn = std::function<Circle3Fit(Points3 points, const PlaneFitFn& plane_fit)>;

struct Circle3Method {
  std::string name;  // "constrained", "projected:<2d-name>", "geometric3d"
  MethodFamily family;
  int min_points;
  std::string reference;
  Circle3FitFn fit;  // e.g. fit(points, plane.fit) for a PlaneMethod `plane`
  Invariance invariance{};
  // Converges to the orthogonal-distance minimum in space (for projected:<m>, that of m in the
  // plane, which is the same for points on a plane).
  bool geometric_minimum = false;
  const Circle2Method* circle2 = nullptr;  // the 2D fitter of projected:<name>; else nullptr
  WithOptionsFn<Circle3FitFn> with_options = nullptr;  // projected:<m>: m's options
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

// The method with options given by name: its own `fit` when `given` is empty (with the fields
// its with_options lists), else its with_options' fit (an error for a method that has none).
// Errors name the method: "method 'lm': no option 'max_iter' (its options: ...)".
ConfiguredFit<Circle2FitFn> fit_with_options(const Circle2Method& method,
                                             std::span<const NamedOption> given);
ConfiguredFit<PlaneFitFn> fit_with_options(const PlaneMethod& method,
                                           std::span<const NamedOption> given);
ConfiguredFit<Circle3FitFn> fit_with_options(const Circle3Method& method,
                                             std::span<const NamedOption> given);

namespace detail {

// fit_with_options without the method's name in an error.
template <typename Method>
ConfiguredFit<decltype(Method::fit)> configured(const Method& method,
                                                std::span<const NamedOption> given) {
  ConfiguredFit<decltype(Method::fit)> out;
  if (method.with_options) out = method.with_options(given);
  if (given.empty()) {
    out.fit = method.fit;  // the descriptor's own, even if it differs from with_options' base
  } else if (!method.with_options) {
    out.error = unknown_option(given.front(), {});
  }
  return out;
}

// The same, with the method's name in front of an error (fit_with_options).
template <typename Method>
ConfiguredFit<decltype(Method::fit)> configured_named(const Method& method,
                                                      std::span<const NamedOption> given) {
  auto out = configured(method, given);
  if (out.error) {
    out.error->message = "method '" + std::string(method.name) + "': " + out.error->message;
  }
  return out;
}

}  // namespace detail

// A with_options for a method `fit(points[, ...], options)` whose options struct lists its
// fields (core/named_options.hpp): `bind(options)` returns the fit with those options, `base`
// are the entry's own. For a project's own descriptors as for the built-in ones.
template <typename FitFn, typename Options, typename Bind>
WithOptionsFn<FitFn> options_by_name(Options base, Bind bind) {
  return [base, bind](std::span<const NamedOption> given) {
    Options options = base;
    ConfiguredFit<FitFn> out;
    out.error = set_named_options(options, given);
    out.fields = named_option_fields(options);
    if (!out.error) out.fit = bind(options);
    return out;
  };
}

// The methods an experiment or benchmark compares: the built-in lists by default; a project
// passes its own (built-ins plus its descriptors). The caller owns the lists, which must outlive
// every use of the set.
struct MethodSet {
  std::span<const Circle2Method> circle2 = circle2_methods();
  std::span<const PlaneMethod> plane = plane_methods();
  // 3D circle methods besides the ones derived from `circle2` (see circle3()).
  std::span<const Circle3Method> extra_circle3 = {};

  // make_circle3_methods(circle2), then extra_circle3. The entries point into `circle2`.
  [[nodiscard]] std::vector<Circle3Method> circle3() const;
};

}  // namespace arcid
