#pragma once
#include "arcid/fitters/axis_method.hpp"

namespace arcid {

struct AxisGeometricOptions {
  int max_iterations = 2000;  // Ceres iterations; status max_iterations when hit
  // max_iterations ≥ 1.
  [[nodiscard]] OptionsError validate() const { return check_iteration_cap(max_iterations); }

  // The fields settable by name (core/named_options.hpp).
  template <typename Visit>
  void fields(Visit&& visit) {
    visit("max_iterations", max_iterations);
  }
};

// The geometric (orthogonal-distance) axis fit as surveyed by Ehrig et al. 2007, J Biomech
// 40:2150 ("geometric axis fit"; cf. Shakarji 1998, J Res NIST 103:633): one axis (point c,
// unit direction a) shared by every marker's circle, each marker m with its own radius r_m and
// offset d_m along the axis; minimise Σ_m Σ_k h² + (ρ − r_m)², h = (v − c)·a − d_m,
// ρ = ‖(v − c) − ((v − c)·a) a‖: the squared distances of the observations to their circles,
// the maximum-likelihood axis under i.i.d. isotropic noise. The gauge (c sliding along a) is
// fixed by d = 0 for the first marker seen in 3 frames, so c is its circle's centre. Ceres
// Levenberg–Marquardt with analytic derivatives, a on SphereManifold<3>, started from bcls.
// With one marker it is the geometric3d circle of the same points. Markers seen in fewer than 3
// frames are left out. Diagnostics: rms_distance (input unit). invalid_options (input unread)
// when options.validate() fails.
AxisFit fit_axis_geometric(const AxisInput& input, const AxisGeometricOptions& options = {});

}  // namespace arcid
