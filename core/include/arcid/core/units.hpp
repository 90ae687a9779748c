// Angle units. The API works in radians; a name ending in `_deg` holds degrees. Lengths carry no
// unit of their own: results come back in the unit of the input.
#pragma once

#include <numbers>

namespace arcid {

inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;
inline constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

constexpr double radians_from_degrees(double degrees) { return degrees * kRadiansPerDegree; }
constexpr double degrees_from_radians(double radians) { return radians * kDegreesPerRadian; }

}  // namespace arcid
