#include "arcid/fitters/registry.hpp"

#include <array>

#include "arcid/fitters/circle2/hyper.hpp"
#include "arcid/fitters/circle2/kasa.hpp"

namespace arcid {
namespace {

// Adapts fit_circle_<name>(points, options = {}) to the registry's plain function pointer.
template <auto Fit>
Circle2Fit with_defaults(Points2 points) {
  return Fit(points, {});
}

constexpr Invariance kFullyInvariant{};

// The built-in 2D circle fitters. Add a method here (one line) and it is listed by the CLI,
// tested by tests/fitters, benchmarked and available to every experiment.
const std::array kCircle2Methods{
    Circle2Method{"hyper", MethodFamily::algebraic, 3,
                  "Al-Sharadqah & Chernov 2009, EJS 3:886, sec. 7 (HyperSVD)",
                  &with_defaults<fit_circle_hyper>, kFullyInvariant},
    Circle2Method{"kasa", MethodFamily::algebraic, 3, "Kasa 1976, IEEE TIM 25:8, eq. 4",
                  &with_defaults<fit_circle_kasa>, kFullyInvariant},
};

}  // namespace

std::string_view to_string(MethodFamily family) {
  switch (family) {
    case MethodFamily::algebraic:
      return "algebraic";
    case MethodFamily::geometric:
      return "geometric";
    case MethodFamily::iterative:
      return "iterative";
  }
  return "unknown";
}

std::span<const Circle2Method> circle2_methods() { return kCircle2Methods; }

const Circle2Method* find_circle2_method(std::string_view name,
                                         std::span<const Circle2Method> methods) {
  for (const auto& m : methods) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

}  // namespace arcid
