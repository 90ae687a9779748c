// Patient tuning of the 2-DOF ankle robot: the screw settings D1, D2 that align the robot's
// passive axes R1, C1 with a patient's identified ankle axes (dissertation §3, §3.3: "D1, D2 can
// be adjusted according to the axes position of each individual patient's foot").
//
// The sole frame [A] — what the tuning needs and `arcid identify` does not give: a frame fixed
// to the foot at standing with origin on the sole, z up (normal to the sole, toward the shank),
// x forward along the foot's long axis, y to the left (medial for the right foot); the sole is
// the plane z = 0. Lengths in metres here (patient_axes_input.hpp converts measured axes).
// Foot placement [A]: the sole lies on the platform; with `rotate_foot_to_uaj` (default) the foot
// is first turned about the vertical through its malleolar point so that the UAJ's horizontal
// projection is parallel to R1 (otherwise the foot's long axis stays along x_p); then it is slid
// along x_p so that the patient's UAJ passes over O_p (platform = sole frame turned by
// `foot_rotation` and translated by `foot_offset`).
//
// Settings by the dissertation's landmark definitions (§3.3), with the axes in place of the
// landmarks:
//   D2 = height above the sole of the UAJ where it crosses the foot's midsagittal plane y = 0
//        (the seed: mean height of the malleoli P3, P4);
//   D1 = horizontal distance, posterior positive, from the point where the STJ meets the heel
//        plane z = heel_point_height (the seed's heel point P6) to the UAJ projected on the
//        horizontal plane (the seed: distance of projected P6 from projected line P3P4).
// A patient whose axes are the robot's own for some (D1, D2) gets exactly those back with zero
// misalignment; otherwise the residual misalignment is reported per axis.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string_view>

#include "arcid/core/types.hpp"
#include "arcid/kinematics/ankle/model.hpp"
#include "arcid/kinematics/robot/design.hpp"
#include "arcid/kinematics/robot/geometry.hpp"
#include "arcid/kinematics/transform.hpp"

namespace arcid {

// The patient's axes at standing in the sole frame, metres (direction signs are ignored).
struct PatientAxes {
  Axis3 uaj;
  Axis3 stj;
};

// The sole frame from three digitized sole landmarks (any frame, any unit): `heel` and `toe` on
// the foot's midline (x from heel to toe; the heel is the origin) and a point on the `medial`
// border (y toward it: left for a right foot; z = x × y up). Returns sole_T_input, the rigid
// transform from the landmarks' frame into the sole frame (translation in the landmarks' unit),
// or nullopt when the points are non-finite, coincident or collinear.
std::optional<Transform3> sole_frame_from_landmarks(const Eigen::Vector3d& heel,
                                                    const Eigen::Vector3d& toe,
                                                    const Eigen::Vector3d& medial);

// An ankle-model parameter set as input: its UAJ and STJ at standing moved from the shank frame
// (x down, y posterior, z medial, mm) into the sole frame with origin P_f (x = −y_shank,
// y = z_shank, z = −x_shank; right foot; a left foot is mirrored back, y → −y), in metres.
PatientAxes patient_axes_from_ankle_model(const AnkleModel& model);

enum class TuningStatus {
  ok,                // settings inside the adjustable ranges
  clamped,           // a setting fell outside its range and was clamped (the output is written)
  out_of_range,      // clamping off: a setting lies outside its range, kept as computed (written)
  degenerate_axes,   // UAJ vertical or parallel to the midsagittal plane, or STJ parallel to
                     // the sole; no output
  non_finite_input,  // NaN/Inf or zero direction; no output
  not_run,           // tune_robot was not called
};
std::string_view to_string(TuningStatus status);

struct TuningOptions {
  // [A] turn the foot on the platform so that its malleolar line is parallel to R1.
  bool rotate_foot_to_uaj = true;
  bool clamp_to_ranges = true;  // false: report the exact settings even outside the ranges
  // Residual distances are evaluated over ± this length along the patient's axis around its
  // landmark point (≈ half a malleolar width / the subtalar region), m.
  double misalignment_half_length = 0.04;
  DesignCheckOptions design{};  // its D lists are replaced by the tuned setting
};

// How far a patient's axis is from the robot's.
struct AxisMisalignment {
  double angle = kNaN;         // angle between the lines (modulo direction sign), rad
  double distance = kNaN;      // common-normal distance between the lines, m
  double max_distance = kNaN;  // max distance of the patient's axis from the robot's over the
                               // ± misalignment_half_length segment, m
};

struct RobotTuning {
  TuningStatus status = TuningStatus::not_run;
  std::string_view message = "tuning was not run";
  bool output_written = false;  // the settings below are written (ok, clamped, out_of_range)
  double d1 = kNaN;             // the settings to use, m
  double d2 = kNaN;
  double d1_exact = kNaN;  // before clamping, m
  double d2_exact = kNaN;
  double foot_rotation = kNaN;  // turn of the foot about the vertical (right hand about z), rad
  // platform coordinates = Rz(foot_rotation)·(sole − malleolar) + malleolar + foot_offset, m
  Eigen::Vector3d foot_offset{kNaN, kNaN, kNaN};
  PatientAxes patient_in_platform;  // the patient's axes in the platform frame
  AxisMisalignment uaj;
  AxisMisalignment stj;
  DesignCheck design;  // the design check re-run at (d1, d2)
};

RobotTuning tune_robot(const RobotGeometry& g, const PatientAxes& patient,
                       const TuningOptions& options = {});

// The robot's own axes R1, C1 at neutral in the platform frame for the settings of `g`: what a
// perfectly matched patient has (in the sole frame up to the foot offset).
PatientAxes robot_axes_in_platform(const RobotGeometry& g);

}  // namespace arcid
