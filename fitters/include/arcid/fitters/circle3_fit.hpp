// The calling convention of every 3D circle fitter: a plane fit, then a circle in that plane.
//
//   Circle3Fit fit_circle3_<name>(Points3 points, ..., const <Name>Options& options = {});
//
// `points` is 3×n in any unit; the circle and plane come back in the same unit and frame. The
// circle's normal is the plane's normal (sign of `canonical_plane`; the rotation sense of an
// axis is fixed later, by `axis_from_circle`). Every method takes the plane fitter as a
// PlaneFitFn (nullptr: `svd`) and reports its failure unchanged. `summary.final_cost` is the
// circle step's own objective on normalized data; `summary.iterations` counts the circle step's.
#pragma once

#include "arcid/core/status.hpp"
#include "arcid/core/types.hpp"
#include "arcid/fitters/circle2_fit.hpp"
#include "arcid/fitters/plane_fit.hpp"

namespace arcid {

struct Circle3Fit {
  Circle3 circle;
  Plane3 plane;  // the plane the circle lies in (geometric3d: the plane of its final circle)
  FitSummary summary;
};

// Three points determine a circle in space: the minimum of every built-in 3D circle fitter,
// checked by its prologue and written in its registry descriptor from here.
inline constexpr int kCircle3MinPoints = 3;

}  // namespace arcid
