#pragma once
#include "arcid/fitters/circle2_fit.hpp"

namespace arcid {

struct Circle2KasaOptions {
  [[nodiscard]] OptionsError validate() const { return std::nullopt; }  // every value is valid
};

// Kåsa (1976), "A circle fitting procedure and its error analysis", IEEE TIM 25:8–14, eq. (4):
// minimise Σ(‖p_i − c‖² − R²)², linear in (a, b, R² − a² − b²). Solved on centred, scaled data
// from the moments (docs/methods.md §2.8): [[Muu, Muv], [Muv, Mvv]]·c = ½(Muz, Mvz),
// R² = ‖c‖² + Mz. Biased toward small circles on short arcs. Needs 3 points.
Circle2Fit fit_circle_kasa(Points2 points, const Circle2KasaOptions& options = {});

}  // namespace arcid
