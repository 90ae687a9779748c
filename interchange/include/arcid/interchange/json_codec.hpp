// The JSON blocks the command line writes and reads — one codec, both directions — so that
// what `arcid identify --json` writes is what `arcid robot tune --axes` reads, and a block's
// layout is defined once. Lengths are in the unit the block names; angles in degrees; NaN is
// written as null (nlohmann-json) and read back as NaN.
//
// Blocks:
//   axis           {"point": [x, y, z], "direction": [x, y, z]}
//   observability  {"singular_values", "rank", "noise_amplification_index",
//                   "condition_number", "o1".."o5", "column_scaled", "jacobian"}
//   identification the whole `arcid identify --json` document: status, methods, "length_unit",
//                  "reference_frame": "input (digitizer)", "axes": {"uaj", "stj"}, fits, angle,
//                  distance, common normal, D-H chain, observability
//   patient axes   an identification (or any document with "axes"), plus "units" (robot tune's
//                  name, "mm" | "m" | "in") or "length_unit", and "frame": {"sole_T_input":
//                  4×4 rows} or {"heel", "toe", "medial"}, or "reference_frame": "sole"
//   design check   `arcid robot design --json`: grid, requirements, leg lengths, both modes, the
//                  seed's values and the findings (design_findings.hpp)
// Readers throw std::invalid_argument naming the missing or malformed field.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "arcid/core/length_unit.hpp"
#include "arcid/core/types.hpp"
#include "arcid/fitters/two_axis_identification.hpp"
#include "arcid/fitters/observability.hpp"
#include "arcid/kinematics/robot/patient_axes_input.hpp"
#include "arcid/kinematics/robot/design.hpp"
#include "arcid/kinematics/robot/trajectory.hpp"
#include "arcid/kinematics/robot/tuning.hpp"

namespace arcid::interchange {

using Json = nlohmann::ordered_json;

template <typename Derived>
Json to_json_array(const Eigen::MatrixBase<Derived>& v) {
  Json a = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

Json axis_to_json(const Axis3& axis);
Axis3 axis_from_json(const Json& j, const std::string& where);

// `jacobian` names the parameters of the Jacobian's columns.
Json observability_to_json(const Observability& o, const std::string& jacobian);
// The singular values, rank, condition number and indices (column scales and the null space
// are not written).
Observability observability_from_json(const Json& j, const std::string& where);

inline constexpr const char* kCircle3JacobianName =
    "circle3: orthogonal distances (h, rho - R) per point over (cx, cy, cz, t1, t2, R)";
inline constexpr const char* kPlaneJacobianName = "plane eq. 10: d_i over (A, B, C, D)";
inline constexpr const char* kCenterJacobianName =
    "centre step eq. 11: e_i over (u, v, R) in the plane";

// The methods and data of an identification, for its document.
struct IdentificationInput {
  std::string plane_method;
  std::string circle_method;
  Points3 dorsi_plantarflexion;
  Points3 inversion_eversion;
  std::optional<LengthUnit> unit;  // nullopt: "input" (the files' unit, unknown)
};
Json identification_to_json(const TwoAxisIdentification& id, const IdentificationInput& input);
// Status, axes, angle, distance, neutral marker and D-H rows of an identification document.
TwoAxisIdentification identification_from_json(const Json& j);

// The patient axes of a document (see the header comment); `default_unit` when it names none.
MeasuredPatientAxes patient_axes_from_json(const Json& j, LengthUnit default_unit);
// Adds the sole frame of `frame` ({"sole_T_input"} or {"heel", "toe", "medial"}, or a document
// holding such a "frame") to `axes`, replacing the one it had.
void set_sole_frame_from_json(MeasuredPatientAxes& axes, const Json& frame);

Json design_check_to_json(const DesignCheck& c, const RobotGeometry& g,
                          const DesignCheckOptions& o);
// The results of a design-check block (the geometry, options and notes are not read back).
DesignCheck design_check_from_json(const Json& j);
// `input` says where the patient's axes came from.
Json tuning_to_json(const RobotTuning& t, const std::string& input, const RobotGeometry& g,
                    const PatientAxes& patient, const DesignCheckOptions& o);
Json trajectory_summary_to_json(const RobotTrajectory& t);

}  // namespace arcid::interchange
