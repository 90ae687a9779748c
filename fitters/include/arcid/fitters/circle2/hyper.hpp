#pragma once
#include "arcid/fitters/circle2_fit.hpp"

namespace arcid {

struct Circle2HyperOptions {
  [[nodiscard]] OptionsError validate() const { return std::nullopt; }  // every value is valid
};

// Hyperaccurate algebraic fit: A. Al-Sharadqah, N. Chernov, "Error analysis for circle fitting
// algorithms", Electron. J. Statist. 3 (2009) 886–911, §7 (constraint N_H = 2T − P, eq. 7.5),
// in the SVD form of Chernov's HyperSVD (docs/methods.md §2.1): minimise 𝐀ᵀM𝐀 subject to 𝐀ᵀN_H𝐀 = 1
// on centred, scaled data. Zero essential radius bias; leading-order covariance = KCR.
// Needs 3 points (the SVD exact branch interpolates them).
Circle2Fit fit_circle_hyper(Points2 points, const Circle2HyperOptions& options = {});

}  // namespace arcid
