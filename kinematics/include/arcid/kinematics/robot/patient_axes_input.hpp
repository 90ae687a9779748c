// The patient's axes as measured — in the digitizer's frame and length unit, as `identify`
// gives them — and their conversion into the sole frame in metres that tune_robot needs
// (robot_tuning.hpp). The measurement does not know where the sole is, so the frame that maps
// the input into the sole frame must be given: a rigid transform sole_T_input, or three
// digitized sole landmarks (sole_frame_from_landmarks). Only axes measured in the sole frame
// itself need neither.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "arcid/core/length_unit.hpp"
#include "arcid/kinematics/robot/tuning.hpp"

namespace arcid {

// Heel and toe on the foot's midline and a point on its medial border, in the input frame.
struct SoleLandmarks {
  Eigen::Vector3d heel;
  Eigen::Vector3d toe;
  Eigen::Vector3d medial;
};

struct MeasuredPatientAxes {
  PatientAxes axes;  // in the input frame and unit
  LengthUnit unit = LengthUnit::mm;
  // The input frame's place: at most one of sole_T_input (4×4, translation in `unit`) and
  // landmarks, or in_sole_frame when the axes were measured in the sole frame.
  std::optional<Eigen::Matrix4d> sole_T_input;
  std::optional<SoleLandmarks> landmarks;
  bool in_sole_frame = false;
};

// Empty when `m` is a rigid transform: finite, a rotation block orthonormal to 1e-9 (what a
// matrix typed with 10 significant digits achieves) with determinant +1, last row (0, 0, 0, 1);
// otherwise what is wrong with it.
std::string rigid_transform_error(const Eigen::Matrix4d& m);

// The axes in the sole frame, metres. Throws std::invalid_argument when no frame is given and
// the input is not the sole frame (saying how to give one), when both are given, when
// sole_T_input is not rigid, or when the landmarks are non-finite, coincident or collinear.
PatientAxes patient_axes_in_sole_frame(const MeasuredPatientAxes& measured);

}  // namespace arcid
