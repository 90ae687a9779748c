// The ankle workspace (dissertation section 2.1, Tables 1-3): the ranges of the sole point P_f
// and of the foot orientation when θdp and θie run through their full ranges, and the extended
// position ranges when the axis directions are uncertain.
//
// Units and frames: positions in millimetres in the seed's table axes, relative to P_f at
// standing: X = −y (anterior), Y = +z (medial for the right foot), Z = −x (up), with x, y, z the
// shank (knee) frame of ankle/model.hpp (the mapping of docs/kinematics.md §1.3). Orientations in
// degrees, R = Rz(yaw)·Ry(pitch)·Rx(roll) of the foot frame in the shank frame (knee-frame
// labels, docs/kinematics.md §1.2).
//
// Extremes are found by dense sampling of the box of inputs (and parameters), then a bounded
// compass search from the best sample of each extreme (local refinement).
//
// Table 3 (extended ranges): the axis directions vary by ±k SD of Isman & Inman's angles
// (AnkleUncertainty) about the nominal axes, a point of each axis held fixed. The dissertation
// does not give its intervals, and its table cannot be reproduced: docs/kinematics.md §1.6.
#pragma once

#include <array>

#include "arcid/core/types.hpp"
#include "arcid/kinematics/ankle/model.hpp"

namespace arcid {

struct PositionRanges {  // mm, table axes X, Y, Z
  Interval x, y, z;
};

struct OrientationRanges {  // degrees
  Interval roll, pitch, yaw;
};

// Table axes of a displacement given in the shank frame.
Eigen::Vector3d table_coordinates(const Eigen::Vector3d& shank_displacement);

// Half-widths (degrees) of the uncertainty box about the nominal axis directions. Angles are
// those of the right-foot parameters in the shank frame (x down, y posterior, z medial):
//   UAJ u = (sin t, cos t·sin φ, −cos t·cos φ): t tilt from the horizontal, φ external rotation
//       from the knee axis (Isman & Inman: 80° ± 4° to the tibia, 84° ± 7° to the foot's axis);
//   STJ u = (sin e, cos e·cos ψ, cos e·sin ψ): e elevation, ψ medial deviation of the horizontal
//       projection from the AP axis (Isman & Inman: 41° ± 9°, 23° ± 11°).
struct AnkleUncertainty {
  double uaj_tilt = 4.0;
  double uaj_rotation = 7.0;
  double stj_elevation = 9.0;
  double stj_deviation = 11.0;

  // k standard deviations of Isman & Inman (1969) on each angle; k = 1 is the default set.
  static AnkleUncertainty isman_inman(double k = 1.0);
};

// The parameters with the angles of AnkleUncertainty moved by the given offsets (degrees).
AnkleParameters perturb_axes(const AnkleParameters& nominal,
                             const std::array<double, 4>& offsets_deg);

struct WorkspaceOptions {
  // Sampling steps: 1° on the inputs (the grid of docs/kinematics.md §1.2), 5 levels per uncertain
  // angle; refinement then converges to `refine_tolerance_deg` on every variable.
  double input_step_deg = 1.0;
  double uncertain_input_step_deg = 5.0;  // coarser input grid inside the 6-D Table 3 search
  int uncertainty_levels = 5;
  bool refine = true;
  double refine_tolerance_deg = 1e-6;
  AnkleUncertainty uncertainty = AnkleUncertainty::isman_inman();
};

struct AnkleWorkspace {
  PositionRanges table1;     // P_f over the input ranges
  OrientationRanges table2;  // foot orientation over the input ranges
  PositionRanges table3;     // P_f over the inputs and the uncertainty box
  double knee_uaj_deg = kNaN;
  double uaj_stj_deg = kNaN;
};

PositionRanges pf_position_ranges(const AnkleModel& model, const WorkspaceOptions& options = {});
OrientationRanges foot_orientation_ranges(const AnkleModel& model,
                                          const WorkspaceOptions& options = {});
PositionRanges extended_pf_position_ranges(const AnkleParameters& nominal,
                                           const WorkspaceOptions& options = {});
AnkleWorkspace compute_ankle_workspace(const AnkleParameters& nominal,
                                       const WorkspaceOptions& options = {});

// The seed's published values (Tables 1-3 and the two angles between axes).
AnkleWorkspace seed_ankle_workspace();

}  // namespace arcid
