// JSON and text pieces shared by `arcid fit3d` and `arcid identify` (nlohmann-json writes NaN
// as null, so a fit that wrote no output shows nulls).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "arcid/fitters/observability.hpp"
#include "json_io.hpp"

namespace arcid::cli {

// {"singular_values", "rank", "noise_amplification_index", ...}: the fields of the fit3d JSON
// contract, then the
// condition number and the other indices. `jacobian` names the parameters of the columns.
inline nlohmann::ordered_json observability_json(const Observability& o,
                                                 const std::string& jacobian) {
  return {{"singular_values", to_json_array(o.singular_values)},
          {"rank", o.rank},
          {"noise_amplification_index", o.o4},
          {"condition_number", o.condition_number},
          {"o1", o.o1},
          {"o2", o.o2},
          {"o3", o.o3},
          {"o4", o.o4},
          {"o5", o.o5},
          {"column_scaled", true},
          {"jacobian", jacobian}};
}

inline constexpr const char* kCircle3JacobianName =
    "circle3: orthogonal distances (h, rho - R) per point over (cx, cy, cz, t1, t2, R)";
inline constexpr const char* kPlaneJacobianName = "plane eq. 10: d_i over (A, B, C, D)";
inline constexpr const char* kCenterJacobianName =
    "centre step eq. 11: e_i over (u, v, R) in the plane";

}  // namespace arcid::cli
