// The joint-axis family of the registry (axis_method.hpp).
#include <algorithm>
#include <string_view>
#include <utility>
#include <vector>

#include "../registry_entry.hpp"
#include "arcid/fitters/axis/arc.hpp"
#include "arcid/fitters/axis/att.hpp"
#include "arcid/fitters/axis/bcls.hpp"
#include "arcid/fitters/axis/geometric_axis.hpp"
#include "arcid/fitters/axis/gl.hpp"
#include "arcid/fitters/axis/mfha.hpp"
#include "arcid/fitters/axis/sara.hpp"
#include "arcid/fitters/axis/two_axis_fit.hpp"
#include "arcid/fitters/axis_method.hpp"

namespace arcid {
namespace {

// Options given as <prefix><name> for one of arc:<p>+<c>'s two methods, without the prefix.
std::vector<NamedOption> with_prefix(std::span<const NamedOption> given, std::string_view prefix) {
  std::vector<NamedOption> out;
  for (const NamedOption& g : given) {
    if (g.name.starts_with(prefix)) out.push_back({g.name.substr(prefix.size()), g.value});
  }
  return out;
}

// arc:<p>+<c>'s options by name: p's as plane.<name>, c's as circle.<name>.
WithOptionsFn<AxisFitFn> arc_options(const PlaneMethod& p, const Circle3Method& c) {
  return [&p, &c](std::span<const NamedOption> given) {
    const ConfiguredFit<PlaneFitFn> plane = detail::configured(p, with_prefix(given, "plane."));
    const ConfiguredFit<Circle3FitFn> circle = detail::configured(c, with_prefix(given, "circle."));
    ConfiguredFit<AxisFitFn> out;
    for (const auto& [fields, prefix] :
         {std::pair{&plane.fields, "plane."}, std::pair{&circle.fields, "circle."}}) {
      for (OptionField f : *fields) {
        f.name = prefix + f.name;
        out.fields.push_back(std::move(f));
      }
    }
    for (const NamedOption& g : given) {
      if (!g.name.starts_with("plane.") && !g.name.starts_with("circle.")) {
        out.error = detail::unknown_option(g, out.fields);
        return out;
      }
    }
    if (plane.error) {
      out.error = plane.error;
      out.error->message = "plane method '" + std::string(p.name) + "': " + plane.error->message;
    } else if (circle.error) {
      out.error = circle.error;
      out.error->message = "circle method '" + c.name + "': " + circle.error->message;
    } else {
      out.fit = [plane_fit = plane.fit, circle_fit = circle.fit](const AxisInput& input) {
        return fit_axis_arc(input, plane_fit, circle_fit);
      };
    }
    return out;
  };
}

}  // namespace

double AxisFit::diagnostic(std::string_view name) const {
  const auto it = std::find_if(diagnostics.begin(), diagnostics.end(),
                               [&](const AxisDiagnostic& d) { return d.name == name; });
  return it == diagnostics.end() ? kNaN : it->value;
}

std::vector<AxisMethod> make_axis_methods(std::span<const PlaneMethod> planes,
                                          std::span<const Circle3Method> circle3) {
  using F = MethodFamily;
  std::vector<AxisMethod> methods{
      {"gl", F::algebraic, 1, false, 1, "Gamage & Lasenby 2002, J Biomech 35:87, eqs. 5-8 (hinge)",
       &fit_axis_gl},
      detail::with_bound_options<fit_axis_bcls>(AxisMethod{
          "bcls", F::iterative, 1, false, 1,
          "Halvorsen 2003, J Biomech 36:999, eqs. 30, 37, 38, 40 (bias-compensated gl)"}),
      detail::with_bound_options<fit_axis_geometric>(AxisMethod{
          "geometric-axis", F::geometric, 1, false, 1,
          "Ehrig et al. 2007, J Biomech 40:2150 (geometric axis fit; Ceres, from bcls)"}),
      {"sara", F::algebraic, 3, true, 1, "Ehrig et al. 2007, J Biomech 40:2150, eq. 2 (SARA)",
       &fit_axis_sara},
      {"att", F::algebraic, 3, true, 1,
       "Ehrig et al. 2007, J Biomech 40:2150 (axis transformation technique)", &fit_axis_att},
      detail::with_bound_options<fit_axis_mfha>(AxisMethod{
          "mfha", F::algebraic, 3, true, 1,
          "Ehrig & Heller 2019, J Biomech 84:4 (mean finite helical axis, w = sin^2(phi/2))"}),
      detail::with_bound_options<fit_axis_two_axis>(AxisMethod{
          "two-axis", F::geometric, 3, true, 2,
          "van den Bogert, Smith & Nigg 1994, J Biomech 27:1477 (2R fit, 12 parameters)"}),
  };
  for (const auto& p : planes) {
    for (const auto& c : circle3) {
      methods.push_back(
          {"arc:" + std::string(p.name) + "+" + c.name, c.family, 1, false, 1,
           "dissertation sec. 4.2-4.3 (one marker's arc) + " + c.reference,
           [&p, &c](const AxisInput& input) { return fit_axis_arc(input, p.fit, c.fit); }, &p, &c,
           arc_options(p, c)});
    }
  }
  return methods;
}

std::span<const AxisMethod> axis_methods() {
  static const std::vector<AxisMethod> methods =
      make_axis_methods(plane_methods(), circle3_methods());
  return methods;
}

ConfiguredFit<AxisFitFn> fit_with_options(const AxisMethod& method,
                                          std::span<const NamedOption> given) {
  return detail::configured_named(method, given);
}

const AxisMethod* find_axis_method(std::string_view name, std::span<const AxisMethod> methods) {
  const auto it = std::find_if(methods.begin(), methods.end(),
                               [&](const AxisMethod& m) { return m.name == name; });
  return it == methods.end() ? nullptr : &*it;
}

}  // namespace arcid
