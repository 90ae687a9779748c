// The length unit of measured points. Readers do not convert: the unit travels with the data
// into every output that reports a length, and only code that mixes units (the robot's metres
// with a digitizer's millimetres) converts, through metres_per().
#pragma once

#include <optional>
#include <string_view>

namespace arcid {

enum class LengthUnit { mm, m, in };

std::string_view to_string(LengthUnit unit);
// "mm", "m" or "in"; nullopt for anything else.
std::optional<LengthUnit> length_unit_from_string(std::string_view text);
// Metres in one `unit` (1e-3, 1, 0.0254).
double metres_per(LengthUnit unit);

}  // namespace arcid
