// The joint-axis methods: a rotation axis (or two) from marker trajectories, the marker-based
// competitors of the arc method (docs/axis-methods.md). Every method is a pure function of its
// input and shares the conventions below, so results of all methods compare directly.
//
// Input. M ≥ 1 markers of the distal segment over N frames (MarkerTrajectories, lab frame) and
// optionally the markers of the proximal segment over the same N frames (≥ 3, not collinear).
// With proximal markers every distal position is first expressed in the proximal segment's
// frame: the proximal pose of each frame is the least-squares rigid fit (rigid_fit.hpp) of its
// markers at the reference frame onto those of that frame, so the proximal frame is the lab
// frame of the reference frame. Without them the lab is the proximal frame.
//
// Reference frame: the first frame that is kept (frame 0 unless dropped). A frame is dropped when
// a proximal marker is missing in it; pose-based methods (sara, att, mfha, two-axis) also drop
// every frame in which a distal marker is missing. Point-based methods (gl, bcls,
// geometric-axis, arc:...) use every observation they have.
//
// Output, in the lab frame of the reference frame and the unit of the input:
//  - axis.direction: unit; sign by the right-hand rule on the motion in frame order, i.e. the
//    one for which Σ_m Σ_k ((v_{m,k} − c) × (v_{m,k+1} − c))·d > 0 over consecutive kept
//    frames (v: distal markers in the proximal frame, c: axis point), as axis_from_circle. If
//    that sum is zero, the largest-magnitude component is positive.
//  - axis.point: the point of the axis nearest to the reference point (options.reference, in
//    the same frame; default: the centroid of the distal markers' mean positions).
//  - summary: a FitSummary (status, message, iterations, final cost on normalized data).
//  - diagnostics: the method's own numbers (name, value), e.g. hinge_index, pose_condition.
//  - two-axis only: `second` (the distal joint's axis where it is at the reference frame, its
//    D-H row from the first axis) and rms_residual.
//
// All methods work on data centred at the centroid of the distal observations and scaled to
// unit rms distance from it, so their tolerances are relative to the motion's size.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "arcid/core/lines.hpp"
#include "arcid/core/markers.hpp"
#include "arcid/core/status.hpp"
#include "arcid/core/types.hpp"
#include "arcid/fitters/registry.hpp"

namespace arcid {

struct AxisInput {
  const MarkerTrajectories* distal = nullptr;
  const MarkerTrajectories* proximal = nullptr;  // nullptr: the lab is the proximal frame
  std::optional<Eigen::Vector3d> reference{};    // default: centroid of the distal mean positions
  int marker = 0;  // arc:... methods: the distal marker whose arc is fitted
};

struct AxisDiagnostic {
  std::string name;
  double value = kNaN;
};

struct SecondAxis {
  Axis3 axis;
  // D-H row (core/lines.hpp) from the first axis to this one; base frame: z = first direction,
  // origin = first point, x = radial direction of the reference point about the first axis.
  DhParameters dh;
};

struct AxisFit {
  FitSummary summary;
  Axis3 axis;
  std::vector<AxisDiagnostic> diagnostics;
  std::optional<SecondAxis> second;  // two-axis only
  double rms_residual = kNaN;        // two-axis: rms 3-D marker residual (input unit)

  // The diagnostic of that name, NaN when absent.
  [[nodiscard]] double diagnostic(std::string_view name) const;
};

// A joint-axis method with its options bound (the registry's AxisMethod::fit), like the other
// families' descriptors: safe to call concurrently.
using AxisFitFn = std::function<AxisFit(const AxisInput& input)>;

struct AxisMethod {
  std::string name;  // "gl", "bcls", ..., "arc:<plane>+<circle3>"
  MethodFamily family;
  int min_markers;        // distal markers needed (fewer: too_few_points)
  bool pose_based;        // needs distal poses (drops frames with a missing distal marker)
  int axes;               // 1, or 2 (two-axis)
  std::string reference;  // paper and equation
  AxisFitFn fit = nullptr;
  const PlaneMethod* plane = nullptr;     // arc:... only
  const Circle3Method* circle = nullptr;  // arc:... only
  // registry.hpp; empty for gl, sara and att, which take none; arc:<p>+<c> takes p's options as
  // plane.<name> and c's as circle.<name>
  WithOptionsFn<AxisFitFn> with_options = nullptr;
};

// gl, bcls, geometric-axis, sara, att, mfha, two-axis, then arc:<p>+<c> for every plane method p
// and 3D circle method c of `circle3` (which must outlive the entries).
std::vector<AxisMethod> make_axis_methods(std::span<const PlaneMethod> planes,
                                          std::span<const Circle3Method> circle3);

// The method with options given by name, as fit_with_options of registry.hpp.
ConfiguredFit<AxisFitFn> fit_with_options(const AxisMethod& method,
                                          std::span<const NamedOption> given);

// make_axis_methods(plane_methods(), circle3_methods()), built once.
std::span<const AxisMethod> axis_methods();
const AxisMethod* find_axis_method(std::string_view name,
                                   std::span<const AxisMethod> methods = axis_methods());

}  // namespace arcid
