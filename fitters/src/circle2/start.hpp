// Initial circles for the iterative 2D fitters (internal): the algebraic fit named by
// Circle2Start, expressed in the normalized coordinates the iterative kernel works in.
#pragma once

#include "arcid/core/normalize.hpp"
#include "arcid/fitters/circle2_fit.hpp"

namespace arcid::detail {

// Runs the chosen closed-form fit on `points` and maps its circle into the coordinates of
// `normalization` (the kernel's own, which the start fit recomputes identically). On failure the
// summary is the start fit's (e.g. degenerate_input for collinear points): an iterative fit
// cannot do better than a start that has no finite circle.
Circle2Fit start_circle(Points2 points, const Normalization2& normalization, Circle2Start start);

}  // namespace arcid::detail
