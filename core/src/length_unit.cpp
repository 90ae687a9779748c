#include "arcid/core/length_unit.hpp"

namespace arcid {

std::string_view to_string(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::mm:
      return "mm";
    case LengthUnit::m:
      return "m";
    case LengthUnit::in:
      return "in";
  }
  return "?";
}

std::optional<LengthUnit> length_unit_from_string(std::string_view text) {
  for (const LengthUnit u : {LengthUnit::mm, LengthUnit::m, LengthUnit::in}) {
    if (text == to_string(u)) return u;
  }
  return std::nullopt;
}

double metres_per(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::mm:
      return 1e-3;
    case LengthUnit::m:
      return 1.0;
    case LengthUnit::in:
      return 0.0254;  // exact by definition (1959)
  }
  return 1.0;
}

}  // namespace arcid
