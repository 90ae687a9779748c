// The SARA linear system shared by sara and att (internal).
#pragma once

#include <vector>

#include "axis_data.hpp"

namespace arcid::detail {

// One frame of Ehrig 2007 eq. 2: R1 c1 + t1 = R2 c2 + t2 for every point of the axis.
struct SegmentPair {
  Pose first, second;
};

struct SymmetricAxis {
  FitSummary summary;
  Axis3 first;                // in the first segment's local frame
  Axis3 second;               // in the second's
  double hinge_index = kNaN;  // s₆/s₁ of the stacked matrix
};

// Stacks A = [R1_k, −R2_k] (3K × 6) and b = t2_k − t1_k; the axis is the right singular vector
// of the smallest singular value (each half normalised), the point x = Σ_{i≤5} (u_iᵀb/s_i) v_i
// (the pseudo-inverse without the 6th component, which would amplify noise along the axis).
// degenerate_input when s₅ ≤ 1e-10 s₁: more than one null direction, i.e. no rotation.
SymmetricAxis solve_symmetric_axis(const std::vector<SegmentPair>& frames);

}  // namespace arcid::detail
