// Centred, scaled moments of a 2D point set (docs/methods.md §1.1): the minimum work of every
// algebraic circle fit, and the reference kernel of the benchmarks.
#pragma once

#include "arcid/core/normalize.hpp"
#include "arcid/core/types.hpp"

namespace arcid {

// Means over the points of products of u, v and z = u² + v², where (u, v) = (p − centroid)/scale.
// By construction of the normalization Muu + Mvv = Mz = 1 (up to rounding).
struct CircleMoments {
  double Muu = 0, Muv = 0, Mvv = 0, Muz = 0, Mvz = 0, Mzz = 0, Mz = 0;
  Eigen::Index n = 0;
};

// One pass over the points with a known normalization.
CircleMoments compute_circle_moments(Points2 points, const Normalization2& normalization);

}  // namespace arcid
