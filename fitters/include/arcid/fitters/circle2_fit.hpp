// The calling convention of every 2D circle fitter:
//
//   Circle2Fit fit_circle_<name>(Points2 points, const <Name>Options& options = {});
//
// `points` is 2×n (one point per column) in any unit; the circle comes back in the same unit
// and frame. No exceptions: every outcome is a FitStatus in `summary`. When
// `summary.output_written` is false the circle is NaN.
//
// `summary.final_cost` is the method's own objective at the solution, evaluated on the normalized
// data (centroid at the origin, rms distance 1 from it), so it is unit-free: Σ(r_i − R)² for
// geometric fits, the algebraic objective 𝐀ᵀM𝐀/𝐀ᵀN𝐀 (mean over points) for algebraic ones.
#pragma once

#include <array>
#include <functional>

#include "arcid/core/named_options.hpp"
#include "arcid/core/status.hpp"
#include "arcid/core/types.hpp"

namespace arcid {

struct Circle2Fit {
  Circle2 circle;
  FitSummary summary;
};

// A 2D circle fitter with its options bound (the registry's Circle2Method::fit). A callable,
// not a plain function pointer, so a method may carry state: options chosen at run time, or a
// fitter written in another language (the Python module's methods). The experiments call it from
// several threads at once, so it must be safe to call concurrently.
using Circle2FitFn = std::function<Circle2Fit(Points2 points)>;

// Three points determine a circle: the minimum of every built-in 2D fitter, passed to its
// prologue and written in its registry descriptor from here (fewer give too_few_points).
inline constexpr int kCircle2MinPoints = 3;

// Which fit an iterative method starts from (all are closed-form, so the start is reproducible).
enum class Circle2Start { hyper, taubin, kasa, pratt };
inline constexpr std::array<EnumName<Circle2Start>, 4> kCircle2StartNames{{
    {"hyper", Circle2Start::hyper},
    {"taubin", Circle2Start::taubin},
    {"kasa", Circle2Start::kasa},
    {"pratt", Circle2Start::pratt},
}};

}  // namespace arcid
