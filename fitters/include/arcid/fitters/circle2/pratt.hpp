#pragma once
#include "arcid/fitters/circle2_fit.hpp"

namespace arcid {

struct Circle2PrattOptions {
  [[nodiscard]] OptionsError validate() const { return std::nullopt; }  // every value is valid
};

// Pratt's algebraic fit: V. Pratt, "Direct least-squares fitting of algebraic surfaces",
// Computer Graphics (SIGGRAPH '87) 21(4) 145–152 (for circles: the constraint B² + C² − 4AD = 1,
// which makes the objective Σ(‖p_i − c‖² − R²)²/R², "Kåsa divided by R²"). Solved in the SVD
// form of Chernov's PrattSVD (docs/methods.md §1.3, §2.4): minimise 𝐀ᵀM𝐀 subject to 𝐀ᵀN_P𝐀 = 1,
// N_P = [[0,0,0,−2],[0,1,0,0],[0,0,1,0],[−2,0,0,0]], on centred, scaled data.
// Essential radius bias +2σ²/R; same centre and η as Hyper, R_P² − R_H² = 4η. Needs 3 points.
Circle2Fit fit_circle_pratt(Points2 points, const Circle2PrattOptions& options = {});

}  // namespace arcid
