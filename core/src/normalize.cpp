#include "arcid/core/normalize.hpp"

#include <limits>

namespace arcid {

bool points_coincide(double scale, double max_abs_coordinate) {
  // 64 ulps: coordinates that differ only by rounding of their own magnitude carry no geometry;
  // a spread below the smallest normal double cannot be divided by safely.
  constexpr double kUlps = 64.0 * std::numeric_limits<double>::epsilon();
  return !(scale > kUlps * max_abs_coordinate && scale >= std::numeric_limits<double>::min());
}

}  // namespace arcid
