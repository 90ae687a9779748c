// Registry lookups for method names given on the command line: the entry, or
// std::invalid_argument (exit 2 from main) naming the unknown method.
#pragma once

#include <stdexcept>
#include <string>

#include "arcid/fitters/registry.hpp"

namespace arcid::cli {

inline constexpr const char* kSeeList = "(see `arcid list`)";

// `hint` follows the message: where the name came from or where the valid names are listed.
inline const Circle2Method& circle2_method_arg(const std::string& name,
                                               const std::string& hint = kSeeList) {
  const Circle2Method* m = find_circle2_method(name);
  if (m == nullptr) throw std::invalid_argument("unknown 2D method '" + name + "' " + hint);
  return *m;
}

inline const PlaneMethod& plane_method_arg(const std::string& name) {
  const PlaneMethod* m = find_plane_method(name);
  if (m == nullptr) throw std::invalid_argument("unknown plane method '" + name + "' " + kSeeList);
  return *m;
}

inline const Circle3Method& circle3_method_arg(const std::string& name) {
  const Circle3Method* m = find_circle3_method(name);
  if (m == nullptr) {
    throw std::invalid_argument("unknown 3D circle method '" + name + "' " + kSeeList);
  }
  return *m;
}

}  // namespace arcid::cli
